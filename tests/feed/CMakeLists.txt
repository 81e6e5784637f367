# A baler's feed (issue 12): when charges arrive, that they overlap nothing, the grown state,
# and baler runs through `stemsim run` (strokes, mass conservation, resume across a charge).
add_executable(feed_unit_tests feed_test.cpp)
target_link_libraries(feed_unit_tests PRIVATE stemsim_feed stemsim_sim stemsim_scenario
  stemsim_test_support GTest::gtest_main)
gtest_discover_tests(feed_unit_tests DISCOVERY_TIMEOUT 60)

if(TARGET stemsim_app AND TARGET stemsim)
  add_executable(feed_run_tests baler_run_test.cpp)
  target_link_libraries(feed_run_tests PRIVATE stemsim_app stemsim_test_support GTest::gtest_main)
  if(STEMSIM_SANITIZE)
    target_compile_definitions(feed_run_tests PRIVATE FEED_TESTS_SANITIZED=1)
  endif()
  add_dependencies(feed_run_tests stemsim)
  gtest_discover_tests(feed_run_tests DISCOVERY_TIMEOUT 60)
endif()
