# Contact and machine tests of issue 3 (broadphase, mesh contacts, load cells, rigs, CLI errors,
# determinism). Some tests run the built `stemsim` binary.
add_executable(contact_sim_tests
  test_support.cpp
  plate_rig.cpp
  broadphase_pairs_test.cpp
  mesh_resolution_test.cpp
  mesh_feature_test.cpp
  mesh_quadrature_test.cpp
  flat_footprint_test.cpp
  newton_third_law_test.cpp
  three_point_bend_test.cpp
  motion_profile_run_test.cpp
  bad_urdf_cli_test.cpp
  thread_determinism_test.cpp
  energy_balance_test.cpp
  mimic_joint_test.cpp
  static_friction_test.cpp
  friction_spring_stiffness_test.cpp
  stem_end_on_plate_test.cpp
  curved_part_test.cpp)
target_link_libraries(contact_sim_tests PRIVATE stemsim_app stemsim_test_support GTest::gtest_main)
target_compile_definitions(contact_sim_tests PRIVATE
  CONTACT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(STEMSIM_SANITIZE)
  # Shorter runs under the sanitizers (about 10x slower).
  target_compile_definitions(contact_sim_tests PRIVATE CONTACT_TESTS_SANITIZED=1)
endif()
add_dependencies(contact_sim_tests stemsim)
gtest_discover_tests(contact_sim_tests DISCOVERY_TIMEOUT 60)
