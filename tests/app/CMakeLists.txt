add_executable(app_tests cli_test.cpp regress_cli_test.cpp sweep_cli_test.cpp report_test.cpp
  regress_units_test.cpp)
target_link_libraries(app_tests PRIVATE stemsim_app stemsim_test_support GTest::gtest_main)
add_dependencies(app_tests stemsim)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
