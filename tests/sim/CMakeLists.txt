add_executable(sim_tests beam_statics_test.cpp beam_dynamics_test.cpp stem_shape_test.cpp
  fill_order_test.cpp bucket_by_key_test.cpp history_apply_test.cpp energy_booking_test.cpp)
target_link_libraries(sim_tests PRIVATE stemsim_sim GTest::gtest_main)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
