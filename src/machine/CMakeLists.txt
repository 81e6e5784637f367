# Machines: URDF kinematics, collision meshes (assimp), prescribed joint motions.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # for XML line numbers in errors
add_library(stemsim_machine STATIC
  welded_mesh.cpp
  mesh_primitives.cpp
  machine_description.cpp
  urdf_xml_locator.cpp
  urdf_machine.cpp
  motion_profile.cpp
  load_driven_joint.cpp)
target_link_libraries(stemsim_machine
  PUBLIC stemsim_core
  PRIVATE assimp::assimp urdfdom::urdfdom_model PkgConfig::TINYXML)
