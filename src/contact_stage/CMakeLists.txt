# The contact stage of a step (physics.md §2-4): exact contact geometry and line quadrature along
# segment axes, the material-pair matrix, and the evaluation of the laws and friction into forces.
add_library(stemsim_contact_stage STATIC
  stem_pair_quadrature.cpp
  mesh_quadrature.cpp
  flat_region.cpp
  contact_evaluation.cpp
  contact_matrix.cpp
  contact_setup.cpp
  contact_stage.cpp
  plastic_work_ledger.cpp)
target_link_libraries(stemsim_contact_stage PUBLIC stemsim_model stemsim_stems stemsim_collision
  stemsim_contact OpenMP::OpenMP_CXX)
