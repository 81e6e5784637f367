# The adaptive time step (issue 13 item 2; src/sim/adaptive_step): the same peak force and
# plastic work as the fixed step, and never above the stable limit of the state it steps.
add_executable(timestep_tests adaptive_step_test.cpp stable_limit_test.cpp mode_limit_test.cpp
  machine_work_test.cpp)
target_include_directories(timestep_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../plastic
  ${CMAKE_CURRENT_SOURCE_DIR}/../checkpoint)
target_link_libraries(timestep_tests PRIVATE stemsim_sim stemsim_scenario stemsim_test_support
  nlohmann_json::nlohmann_json GTest::gtest_main)
if(STEMSIM_SANITIZE)
  # Debug + ASan is ~35x slower: the comparisons run in the Release build only.
  target_compile_definitions(timestep_tests PRIVATE PLASTIC_TESTS_SANITIZED=1)
endif()
if(TARGET stemsim)
  add_dependencies(timestep_tests stemsim)  # the shipped bulk box runs through the program
endif()
gtest_discover_tests(timestep_tests DISCOVERY_TIMEOUT 60)
