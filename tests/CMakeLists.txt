# DryCell unit tests: one GoogleTest executable, each TEST registered with ctest.
include(GoogleTest)

add_executable(drycell_tests
  test_kernel.cpp
  test_newton.cpp
  test_momentum.cpp
  test_energy.cpp
  test_metrics.cpp
  test_eos_osmosis.cpp
  test_young_laplace.cpp
  test_threads.cpp
  test_case_errors.cpp
  test_case_limits.cpp
  test_run_folder.cpp
  test_golden.cpp
  test_fuzz_cases.cpp
  test_composition.cpp
  test_stability_guard.cpp
  test_tissue.cpp
  test_calibration.cpp
  test_checks.cpp
  test_checkpoint.cpp
  test_hard_cases.cpp
  test_accuracy_study.cpp
  test_cli.cpp
  test_probe.cpp
)
target_link_libraries(drycell_tests PRIVATE drycell_validation drycell_accuracy GTest::gtest_main)
target_compile_definitions(drycell_tests PRIVATE
  DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DRYCELL_BINARY="$<TARGET_FILE:drycell>")
# The case-error test runs the CLI: build it first.
add_dependencies(drycell_tests drycell)

# Passive OpenMP waiting: on a machine shared with other runs, spinning
# threads slow the two-thread test by an order of magnitude.
gtest_discover_tests(drycell_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 120 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The report scripts under checkout paths of several lengths (a gnuplot string-length bug once
# broke CI's report only; see the script).
add_test(NAME report_long_path COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report_long_path.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(report_long_path PROPERTIES TIMEOUT 120)
