#pragma once
// The benchmark bed (bench/bench-box.yaml, machines/bench-box/bench-box.urdf): the scenario
// with its contact laws as shipped (plastic, machines/plate-press/*.yaml) or swapped for the
// linear law of seed Eq. (1), built into a Model and initial State.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "scenario/scenario.hpp"
#include "contact_stage/contact_matrix.hpp"
#include "sim/model_builder.hpp"

namespace stemsim::bench {

enum class LawChoice { Plastic, Linear };

/// Linear spring constant used for the comparison (N/m): the plastic elastic slope
/// k_e = 9e6 N/m^2 times a 5 mm contact length, so both laws see similar forces.
inline constexpr double kLinearStiffness = 4.5e4;

struct BenchScene {
  Scenario scenario;
  BuiltScenario built;
};

/// Reads the scenario, optionally swaps every contact law for the linear law (same damping,
/// same friction), and builds it. `stems` overrides the stem count (0 = as in the file).
BenchScene load_bench_scene(const std::filesystem::path& yaml, LawChoice law, int stems);

/// The law swap alone, on a scenario's materials.
void use_linear_law(std::map<std::string, MaterialSpec>& materials);

/// The contact matrix of `model` with every law swapped for the linear law (ContactMatrix
/// compiles from the model's copy of the materials, so the swap is made on a model copy).
std::shared_ptr<const ContactMatrix> linear_contact_matrix(const Scenario& scenario,
                                                           const Model& model);

}  // namespace stemsim::bench
