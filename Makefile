# Thin wrapper for the user commands; the build itself is CMake.
BUILD ?= build
JOBS  ?= $(shell nproc)
PROFILE ?= quick

.PHONY: deps build test validate bench clean

deps:
	@./scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

validate: build
	@./$(BUILD)/validation/drycell-validate --profile $(PROFILE) --build $(BUILD)

bench: build
	@./scripts/bench.sh $(BUILD)

clean:
	rm -rf $(BUILD) reports/out
