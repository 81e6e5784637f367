#include "bench_scene.hpp"

#include <set>

#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"

namespace stemsim::bench {

void use_linear_law(std::map<std::string, MaterialSpec>& materials) {
  for (auto& [name, material] : materials) {
    for (auto& [partner, spec] : material.contact) {
      spec.model = "linear";
      spec.k = kLinearStiffness;
      spec.has_damage = false;
    }
  }
}

std::shared_ptr<const ContactMatrix> linear_contact_matrix(const Scenario& scenario,
                                                           const Model& model) {
  Scenario linear_scenario = scenario;
  use_linear_law(linear_scenario.materials);
  Model linear_model = model;
  for (MaterialInfo& m : linear_model.materials) {
    m.spec = linear_scenario.materials.at(m.spec.name);
  }
  std::vector<std::string> link_materials;
  if (model.machine) {
    const std::set<std::string> unique(model.machine->link_material.begin(),
                                       model.machine->link_material.end());
    link_materials.assign(unique.begin(), unique.end());  // as contact_setup.cpp orders them
  }
  return std::make_shared<const ContactMatrix>(linear_scenario, linear_model, link_materials);
}

BenchScene load_bench_scene(const std::filesystem::path& yaml, LawChoice law, int stems) {
  BenchScene scene;
  scene.scenario = read_scenario(yaml);
  if (stems > 0) {
    for (StemGroupSpec& g : scene.scenario.stems) g.count = stems;
  }
  if (law == LawChoice::Linear) use_linear_law(scene.scenario.materials);
  scene.built = build_scenario(scene.scenario);
  return scene;
}

}  // namespace stemsim::bench
