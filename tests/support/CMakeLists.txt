# Helpers shared by the test suites: temporary folders, text files, running the stemsim CLI,
# repository paths, the shipped wheat material block. Suites that run the CLI also add_dependencies(<suite> stemsim).
add_library(stemsim_test_support STATIC temp_dir.cpp text_file.cpp cli_runner.cpp repo_paths.cpp
  wheat_material.cpp)
target_include_directories(stemsim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stemsim_test_support PUBLIC GTest::gtest)
target_compile_definitions(stemsim_test_support PRIVATE STEMSIM_SOURCE_DIR="${STEMSIM_SOURCE_DIR}")
if(TARGET stemsim)
  target_compile_definitions(stemsim_test_support PRIVATE STEMSIM_BINARY="$<TARGET_FILE:stemsim>")
else()
  # No app in this tree: run_stemsim then exits 127 (command not found).
  target_compile_definitions(stemsim_test_support PRIVATE STEMSIM_BINARY="stemsim-not-built")
endif()
