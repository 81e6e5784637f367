add_library(stemsim_sim STATIC
  axis_quadrature.cpp
  body_forces.cpp
  broadphase.cpp
  tree_pair_search.cpp
  contact_evaluation.cpp
  contact_matrix.cpp
  contact_setup.cpp
  contact_stage.cpp
  integrator.cpp
  joint_forces.cpp
  link_mesh_bvh.cpp
  model_builder.cpp
  simulation.cpp
  stable_time_step.cpp
  stem_builder.cpp
  stem_placement.cpp
)
target_link_libraries(stemsim_sim PUBLIC stemsim_core stemsim_scenario stemsim_geometry
  stemsim_machine stemsim_contact PkgConfig::BULLET OpenMP::OpenMP_CXX)
