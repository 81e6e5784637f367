add_executable(output_tests
  csv_test.cpp
  vtk_series_test.cpp
  summary_json_test.cpp
  svg_plot_test.cpp
  atomic_write_test.cpp)
target_link_libraries(output_tests PRIVATE stemsim_output stemsim_test_support GTest::gtest_main)
target_compile_definitions(output_tests PRIVATE
  OUTPUT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(output_tests)
