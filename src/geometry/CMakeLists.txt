# Exact double-precision contact geometry: closest points and the de-duplicated mesh query
# (physics.md §2 "Contact geometry"; dependency-notes.md: why we do our own narrowphase).
add_library(stemsim_geometry STATIC
  point_segment.cpp
  segment_segment.cpp
  point_triangle.cpp
  segment_triangle.cpp
  aabb_tree.cpp
  triangle_mesh.cpp
  mesh_primitives.cpp)
target_link_libraries(stemsim_geometry PUBLIC stemsim_core)
