# drycell_bench, the Google Benchmark timings of the solver on the real case
# files (see bench/README.md; scripts/bench.sh runs it, compares with
# baseline.json and draws the report). The accuracy-cost study runs cases
# through the validation runner and lives in validation/accuracy/; its study
# files stay in bench/accuracy/.
if(DRYCELL_BENCH)
  add_executable(drycell_bench drycell_bench.cpp)
  target_link_libraries(drycell_bench PRIVATE drycell_io benchmark::benchmark OpenMP::OpenMP_CXX)
  target_compile_definitions(drycell_bench PRIVATE DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
