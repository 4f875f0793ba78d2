# Thin wrapper for the user commands; the build itself is CMake.
BUILD ?= build
JOBS  ?= $(shell nproc)
PROFILE ?= quick

.PHONY: deps configure build test sanitize validate bench accuracy study clean

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in its
# own build folder. Tests labelled no_sanitize (long stability runs, several
# times slower under the sanitizers, and exercising no code the others miss)
# are left out; see tests/CMakeLists.txt. A sanitizer report exits 86, so a
# test of drycell's exit status (0, 1, 2) cannot take it for an answer.
SANITIZE_BUILD ?= build-sanitize
sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Release -DDRYCELL_SANITIZE=ON -DDRYCELL_BENCH=OFF >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	@cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:exitcode=86 UBSAN_OPTIONS=print_stacktrace=1:exitcode=86 \
	  ctest --output-on-failure -j $(JOBS) -LE no_sanitize

# Builds only the two programs validation runs (not the tests or benchmarks).
validate: configure
	@cmake --build $(BUILD) -j $(JOBS) --target drycell drycell-validate
	@./$(BUILD)/validation/drycell-validate --profile $(PROFILE) --build $(BUILD)

bench: build
	@./scripts/bench.sh $(BUILD)

# The accuracy-cost study alone, with its figures: make accuracy STUDY=bench/accuracy/full.toml
STUDY ?= bench/accuracy/quick.toml
accuracy: configure
	@cmake --build $(BUILD) -j $(JOBS) --target drycell drycell-accuracy
	@./scripts/accuracy-report.sh $(STUDY) $(BUILD)

# A study (docs/studies.md): make study STUDYFILE=studies/smoke.toml ENGINE=slurm
STUDYFILE ?= studies/smoke.toml
ENGINE ?= local
study: configure
	@cmake --build $(BUILD) -j $(JOBS) --target drycell drycell-study
	@./$(BUILD)/validation/drycell-study $(STUDYFILE) --engine $(ENGINE) --build $(BUILD)

clean:
	rm -rf $(BUILD) reports/out
