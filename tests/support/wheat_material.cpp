#include "wheat_material.hpp"

#include "repo_paths.hpp"

namespace stemsim::test {

std::string wheat_materials_yaml(const std::string& friction) {
  const std::string press = source_path("machines/plate-press").string();
  return "materials:\n"
         "  wheat:\n"
         "    wall_density: 1500\n"
         "    youngs_modulus: 5.0e9\n"
         "    shear_modulus: 4.0e8\n"
         "    joint_damping: 0.05\n"
         "    contact:\n"
         "      steel: {params: " + press + "/wheat-steel.yaml}\n"
         "      wheat: {params: " + press + "/wheat-wheat.yaml}\n"
         "    friction: " + friction + "\n";
}

}  // namespace stemsim::test
