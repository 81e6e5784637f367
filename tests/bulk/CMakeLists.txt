# Bulk compression (issue 11): phases (settle by the energy criterion or max_time), fills
# without overlaps and reproducible, bulk density and pressure columns, the Faborode fit,
# the quasi-static warning and bad phases/bulk input.
add_executable(bulk_unit_tests faborode_fit_test.cpp fill_test.cpp)
target_link_libraries(bulk_unit_tests PRIVATE stemsim_bulk stemsim_sim stemsim_test_support
  GTest::gtest_main)
gtest_discover_tests(bulk_unit_tests DISCOVERY_TIMEOUT 60)

if(TARGET stemsim_app AND TARGET stemsim)
  add_executable(bulk_run_tests phases_test.cpp bulk_columns_test.cpp bulk_input_test.cpp
    thin_straw_bed_test.cpp quasi_static_loading_test.cpp bed_energy_balance_test.cpp)
  target_link_libraries(bulk_run_tests PRIVATE stemsim_app stemsim_test_support GTest::gtest_main
    GTest::gmock)
  if(STEMSIM_SANITIZE)
    target_compile_definitions(bulk_run_tests PRIVATE BULK_TESTS_SANITIZED=1)
  endif()
  add_dependencies(bulk_run_tests stemsim)
  gtest_discover_tests(bulk_run_tests DISCOVERY_TIMEOUT 60)
endif()
