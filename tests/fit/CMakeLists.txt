# `stemsim fit` (src/fit): CSV reading, branch splitting, recovery of a known law from
# synthetic measurements (also from an independent formula), several samples, --validate,
# params file read back by the scenario reader, CLI exit codes.
if(TARGET stemsim_fit)
  add_executable(fit_tests
    csv_reader_test.cpp
    branches_test.cpp
    fit_recovery_test.cpp
    independent_recovery_test.cpp
    samples_test.cpp
    fit_validate_cli_test.cpp
    params_roundtrip_test.cpp
    fit_cli_test.cpp)
  target_link_libraries(fit_tests PRIVATE stemsim_fit stemsim_scenario stemsim_test_support
    GTest::gtest_main GTest::gmock)
  add_dependencies(fit_tests stemsim)
  gtest_discover_tests(fit_tests DISCOVERY_TIMEOUT 60)
endif()
