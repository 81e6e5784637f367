if(TARGET stemsim_geometry)
  add_executable(geometry_tests
    point_triangle_test.cpp
    segment_segment_test.cpp
    segment_triangle_test.cpp
    aabb_tree_test.cpp
    triangle_mesh_test.cpp
    mesh_signed_distance_test.cpp
    mesh_sign_concave_test.cpp)
  target_link_libraries(geometry_tests PRIVATE stemsim_geometry GTest::gtest_main)
  # The brute-force references (dense sampling over thousands of configurations) take minutes
  # unoptimised: the test code itself is optimised in every build type.
  target_compile_options(geometry_tests PRIVATE -O2)
  gtest_discover_tests(geometry_tests)
endif()
