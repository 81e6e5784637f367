if(TARGET stemsim_contact)
  add_executable(contact_tests
    piecewise_cubic_test.cpp
    virgin_curve_test.cpp
    plastic_curve_set_test.cpp
    plastic_law_test.cpp
    series_split_test.cpp
    restitution_test.cpp
    friction_test.cpp
    normal_model_test.cpp)
  target_link_libraries(contact_tests PRIVATE stemsim_contact GTest::gtest_main)
  gtest_discover_tests(contact_tests)
endif()
