# Stems as chains of capsule segments: building them from the scenario's stem groups, placing
# them without overlaps, their tube sections and plastic-history nodes.
add_library(stemsim_stems STATIC
  history_nodes.cpp
  stem_builder.cpp
  stem_placement.cpp)
target_link_libraries(stemsim_stems PUBLIC stemsim_model OpenMP::OpenMP_CXX)
