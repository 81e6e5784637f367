if(TARGET stemsim_machine)
  add_executable(machine_tests
    test_support.cpp
    welded_mesh_test.cpp
    urdf_machine_test.cpp
    shipped_machines_test.cpp
    kinematics_test.cpp
    motion_profile_test.cpp)
  target_link_libraries(machine_tests PRIVATE stemsim_machine stemsim_test_support
    GTest::gtest_main)
  gtest_discover_tests(machine_tests)
endif()
