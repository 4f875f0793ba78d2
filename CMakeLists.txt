cmake_minimum_required(VERSION 3.20)
project(DryCell VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# -O3 without -ffast-math: results must not depend on the compiler reordering sums.
# -fno-math-errno changes no value: sqrt is then the one instruction, with no
# errno branch in the pair loops.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -fno-math-errno -DNDEBUG")
# No fused multiply-add contraction (GCC's C++ default is "fast"): on a target
# with FMA (aarch64, -march=native) a*b+c would round once instead of twice
# and the golden files (bitwise, tests/golden/) would differ by machine.
add_compile_options(-ffp-contract=off)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# make sanitize (build-sanitize/): the same optimised code with AddressSanitizer
# and UndefinedBehaviorSanitizer; any report stops the test that triggered it.
option(DRYCELL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(DRYCELL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(driver)
add_subdirectory(app)
add_subdirectory(validation)
option(DRYCELL_BENCH "Build the Google Benchmark timings" ON)
add_subdirectory(bench)

option(DRYCELL_TESTS "Build the GoogleTest suite" ON)
if(DRYCELL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
