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
  test_checks_csv.cpp
  test_claims.cpp
  test_step_twins.cpp
  test_profile.cpp
  test_checkpoint.cpp
  test_hard_cases.cpp
  test_accuracy_study.cpp
  test_cli.cpp
  test_probe.cpp
  test_fluid_spacing.cpp
  test_cell_contact.cpp
  test_readings.cpp
  test_settling.cpp
  test_study_stats.cpp
  test_study_plan.cpp
  test_study_report.cpp
  test_report_figures.cpp
  test_report_pages.cpp
  test_calibration_table.cpp
  test_run_tables.cpp
  test_registry.cpp
  test_settle.cpp
  test_adaptive_ramp.cpp
  test_cell_height_reaction.cpp
)
target_link_libraries(drycell_tests PRIVATE drycell_driver drycell_validation drycell_accuracy drycell_study GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(drycell_tests PRIVATE
  DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DRYCELL_BINARY="$<TARGET_FILE:drycell>")
# The case-error test runs the CLI: build it first.
add_dependencies(drycell_tests drycell)

# Passive OpenMP waiting: on a machine shared with other runs, spinning
# threads slow the two-thread test by an order of magnitude.
# Under the sanitizers everything runs a few times slower: a longer timeout.
if(DRYCELL_SANITIZE)
  set(DRYCELL_TEST_TIMEOUT 600)
else()
  set(DRYCELL_TEST_TIMEOUT 120)
endif()
# The longest runs (a porous grape tissue and a prescribed-moisture cell
# driven far, ~half a minute each in Release; a seven-cell tissue settled
# twice, ~1 minute) are labelled no_sanitize: `make sanitize` leaves them
# out. They run the same step loop, effects and guard the shorter tests run
# under the sanitizers, only for longer, and would add most of the
# sanitizer run's time.
# Their timeout is a hang guard of its own: the seven-cell tissue took 68-79 s
# alone and 120 s (timed out) beside another long test under `ctest -j 2` on a
# loaded 2-core machine (2026-12-21).
set(DRYCELL_LONG_TEST_TIMEOUT 360)
set(DRYCELL_LONG_TESTS "HardCases.GrapePorousTissueDrivenToATenth:HardCases.PrescribedMoistureNeedsTheHalfStepDensity:FastSettle.TissueReachesTheDynamicsEquilibrium:CellHeightReaction.FilledMiniTissueComesToRestWhereTheOneWayCouplingCycles")
gtest_discover_tests(drycell_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 30
  TEST_FILTER "-${DRYCELL_LONG_TESTS}"
  PROPERTIES TIMEOUT ${DRYCELL_TEST_TIMEOUT} ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
gtest_discover_tests(drycell_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 30
  TEST_FILTER "${DRYCELL_LONG_TESTS}"
  PROPERTIES TIMEOUT ${DRYCELL_LONG_TEST_TIMEOUT} ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS no_sanitize)

# The report scripts under checkout paths of several lengths (a gnuplot string-length bug once
# broke CI's report only; see the script).
add_test(NAME report_long_path COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report_long_path.sh ${CMAKE_SOURCE_DIR})
# Shell and gnuplot: no C++ of ours to sanitize beyond what the other tests run.
set_tests_properties(report_long_path PROPERTIES TIMEOUT 300 LABELS no_sanitize SKIP_RETURN_CODE 77)

# The study engines end to end (tests/test_study_slurm.cpp): the smoke study through the local
# runner and through real sbatch, results compared byte for byte. Skipped (GTEST_SKIP) when no
# Slurm cluster answers; .ci/run starts one (scripts/local-slurm.sh). Its own executable for its
# longer timeout.
add_executable(drycell_study_slurm_test test_study_slurm.cpp)
target_link_libraries(drycell_study_slurm_test PRIVATE drycell_study GTest::gtest_main)
target_compile_definitions(drycell_study_slurm_test PRIVATE
  DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DRYCELL_BUILD_DIR="${CMAKE_BINARY_DIR}"
  DRYCELL_STUDY_BINARY="$<TARGET_FILE:drycell-study>")
add_dependencies(drycell_study_slurm_test drycell drycell-study)
gtest_discover_tests(drycell_study_slurm_test
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS no_sanitize)

# The include layers (tools/check_includes.py, docs/architecture.md): no include cycle among
# our own units, and each folder includes only the layers below it. The self-test runs the
# checker on a made-up tree with one cycle and one wrong-way include, which it must report.
add_test(NAME IncludeLayers.NoCycleAndOneWay COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/check_includes.py ${CMAKE_SOURCE_DIR})
add_test(NAME IncludeLayers.CheckerFindsACycle COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/check_includes.py --self-test)
set_tests_properties(IncludeLayers.NoCycleAndOneWay IncludeLayers.CheckerFindsACycle PROPERTIES TIMEOUT 60)
