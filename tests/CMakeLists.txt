# Each test folder registers its own gtest executables with gtest_discover_tests; support/ is
# the helper library they link (always built, not a test folder).
include(GoogleTest)
add_subdirectory(support)
set(STEMSIM_SKIP_TEST_DIRS "" CACHE STRING "Test folders not to build (developer convenience)")
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT name STREQUAL "support"
     AND NOT name IN_LIST STEMSIM_SKIP_TEST_DIRS)
    add_subdirectory(${dir})
  endif()
endforeach()
