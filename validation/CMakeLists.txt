add_library(drycell_validation STATIC results.cpp reference.cpp checks.cpp runner.cpp profile.cpp report_data.cpp report_pages.cpp
  readings.cpp settling.cpp calibration_table.cpp head_revision.cpp step_twins.cpp
  study/text_edit.cpp  # the case-file edits the step twins and the studies share
  checks/verdict.cpp checks/case_set.cpp checks/measures.cpp checks/units.cpp checks/health.cpp checks/literature.cpp
  checks/claims.cpp
  figures/figure_data.cpp figures/series.cpp figures/metrics_figure.cpp figures/sweep_figures.cpp
  figures/stability_figure.cpp figures/tissue_picture.cpp figures/report_figures.cpp figures/text_layout.cpp)
target_include_directories(drycell_validation PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(drycell_validation drycell_git_revision)  # validation/head_revision.cpp's header
find_package(Threads REQUIRED)
target_link_libraries(drycell_validation PUBLIC drycell_io Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
# The accuracy-cost study (always built: make validate draws its figure): study
# files in bench/accuracy/*.toml, cases run through the runner above.
add_library(drycell_accuracy STATIC accuracy/accuracy_study.cpp accuracy/accuracy_figures.cpp)
target_link_libraries(drycell_accuracy PUBLIC drycell_validation)
add_executable(drycell-accuracy accuracy/main.cpp)
target_link_libraries(drycell-accuracy PRIVATE drycell_accuracy CLI11::CLI11)
target_compile_definitions(drycell-accuracy PRIVATE DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(drycell-validate main.cpp)
target_link_libraries(drycell-validate PRIVATE drycell_validation drycell_accuracy CLI11::CLI11)
target_compile_definitions(drycell-validate PRIVATE DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Studies (docs/studies.md): layout ensembles and parameter axes, local or Slurm engine.
find_package(nlohmann_json 3 REQUIRED)
add_library(drycell_study STATIC study/spec.cpp study/layouts.cpp study/plan.cpp
  study/stats.cpp study/report.cpp study/figures.cpp study/slurm.cpp)
target_link_libraries(drycell_study PUBLIC drycell_validation PRIVATE nlohmann_json::nlohmann_json)
add_executable(drycell-study study/main.cpp)
target_link_libraries(drycell-study PRIVATE drycell_study CLI11::CLI11)
target_compile_definitions(drycell-study PRIVATE DRYCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
