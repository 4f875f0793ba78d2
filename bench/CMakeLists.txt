# The accuracy-cost study (always built: make validate draws its figure) and
# drycell_bench, the Google Benchmark timings of the solver on the real case
# files (see bench/README.md; scripts/bench.sh runs it, compares with
# baseline.json and draws the report).
add_library(drycell_accuracy STATIC accuracy_study.cpp)
target_include_directories(drycell_accuracy PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(drycell_accuracy PUBLIC drycell_validation)
add_executable(drycell-accuracy accuracy_main.cpp)
target_link_libraries(drycell-accuracy PRIVATE drycell_accuracy CLI11::CLI11)
target_compile_definitions(drycell-accuracy PRIVATE DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(DRYCELL_BENCH)
  add_executable(drycell_bench drycell_bench.cpp)
  target_link_libraries(drycell_bench PRIVATE drycell_io benchmark::benchmark OpenMP::OpenMP_CXX)
  target_compile_definitions(drycell_bench PRIVATE DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
