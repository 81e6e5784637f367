# Candidate pairs: Bullet's broadphase and our AABB trees over segments and machine meshes.
add_library(stemsim_collision STATIC
  broadphase.cpp
  tree_pair_search.cpp
  link_mesh_bvh.cpp)
target_link_libraries(stemsim_collision PUBLIC stemsim_model PkgConfig::BULLET OpenMP::OpenMP_CXX)
