packbed_add_test_suite(tests_app packbed::core packbed::geometry packbed::porosity packbed::drop packbed::dem
  CLI11::CLI11 OpenMP::OpenMP_CXX)
# The app's compare/sweep/calibrate units (and pack_run, which they build on) are tested in-process
# too; main.cpp is not compiled in. End-to-end tests run the real binary, so build it first.
target_sources(tests_app PRIVATE
  ${PROJECT_SOURCE_DIR}/app/pack_run.cpp ${PROJECT_SOURCE_DIR}/app/scene_options.cpp
  ${PROJECT_SOURCE_DIR}/app/compare_table.cpp ${PROJECT_SOURCE_DIR}/app/overlay_plot.cpp
  ${PROJECT_SOURCE_DIR}/app/sweep_grid.cpp ${PROJECT_SOURCE_DIR}/app/sweep_record.cpp
  ${PROJECT_SOURCE_DIR}/app/sweep_table.cpp ${PROJECT_SOURCE_DIR}/app/rank_correlation.cpp
  ${PROJECT_SOURCE_DIR}/app/calibration.cpp)
add_dependencies(tests_app packbed)
