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
# Load-driven joints (issue 12 item 2): the joint dynamics in process, and bad input and
# --resume through the built `stemsim`.
if(TARGET stemsim_app AND TARGET stemsim)
  add_executable(load_driven_tests load_driven_joint_test.cpp load_driven_cli_test.cpp)
  target_link_libraries(load_driven_tests PRIVATE stemsim_app stemsim_test_support
    GTest::gtest_main)
  if(STEMSIM_SANITIZE)
    target_compile_definitions(load_driven_tests PRIVATE LOAD_DRIVEN_TESTS_SANITIZED=1)
  endif()
  add_dependencies(load_driven_tests stemsim)
  gtest_discover_tests(load_driven_tests DISCOVERY_TIMEOUT 60)
endif()
