#include "bench_scene.hpp"

#include "scenario/scenario_reader.hpp"

namespace stemsim::bench {

BenchScene load_bench_scene(const std::filesystem::path& yaml, LawChoice law, int stems) {
  BenchScene scene;
  scene.scenario = read_scenario(yaml);
  if (stems > 0) {
    for (StemGroupSpec& g : scene.scenario.stems) g.count = stems;
  }
  if (law == LawChoice::Linear) {
    for (auto& [name, material] : scene.scenario.materials) {
      for (auto& [partner, spec] : material.contact) {
        spec.model = "linear";
        spec.k = kLinearStiffness;
        spec.has_damage = false;
      }
    }
  }
  scene.built = build_scenario(scene.scenario);
  return scene;
}

}  // namespace stemsim::bench
