add_executable(scenario_tests
  distribution_test.cpp
  overrides_test.cpp
  scenario_errors_test.cpp
  scenario_full_test.cpp)
target_link_libraries(scenario_tests PRIVATE stemsim_scenario stemsim_test_support
  GTest::gtest_main GTest::gmock)
gtest_discover_tests(scenario_tests)
