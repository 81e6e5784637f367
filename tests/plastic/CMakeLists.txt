# System tests of the data-based plastic contact law with damage (issue 4, physics.md §2):
# plate press cycles, energy, residual deformation, stem crossings, damage, bad input, outputs.
if(TARGET stemsim_app AND TARGET stemsim)
  add_executable(plastic_sim_tests
    plate_cycle_test.cpp
    residual_contact_test.cpp
    stem_crossing_test.cpp
    damage_test.cpp
    bad_parameters_test.cpp
    plastic_outputs_test.cpp
    energy_release_warning_test.cpp
    crossing_history_test.cpp
    fracture_energy_test.cpp
    sampled_law_test.cpp
    stem_end_test.cpp
    cap_blend_energy_test.cpp
    plastic_work_ledger_test.cpp)
  target_link_libraries(plastic_sim_tests PRIVATE stemsim_app stemsim_test_support
    GTest::gtest_main)
  if(STEMSIM_SANITIZE)
    # Shorter runs under the sanitizers (Debug + ASan is about 35x slower than Release).
    target_compile_definitions(plastic_sim_tests PRIVATE PLASTIC_TESTS_SANITIZED=1)
  endif()
  add_dependencies(plastic_sim_tests stemsim)
  gtest_discover_tests(plastic_sim_tests DISCOVERY_TIMEOUT 60)
endif()
