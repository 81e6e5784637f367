// Issue 3 / physics.md §4: Newton's third law for the load cells. In a pressing run (two
// crossed layers of stems between two plates that are both load cells, plate, stem-stem and
// friction contacts) without gravity or point loads, the joint forces sum to zero, so at
// every step the sum of the forces on all segments equals minus the sum of the link loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

namespace stemsim::test {
namespace {

struct Balance {
  Vec3 stems = Vec3::Zero();  // N, sum of state.force over segments
  Vec3 links = Vec3::Zero();  // N, sum of the load cells
  double link_scale = 0.0;    // N, sum of |link load|
};

Balance balance(const Simulation& sim) {
  Balance b;
  for (const Vec3& f : sim.state().force) b.stems += f;
  for (const LinkLoad& l : sim.link_loads()) {
    b.links += l.force;
    b.link_scale += l.force.norm();
  }
  return b;
}

TEST(NewtonThirdLaw, LinkLoadsEqualMinusTheContactForceOnTheStemsEveryStep) {
  const Scenario sc = read_scenario(data_dir() / "press-few-stems.yaml");
  ASSERT_EQ(sc.simulation.gravity.norm(), 0.0);
  BuiltScenario built = build_scenario(sc);
  ASSERT_TRUE(built.model->loads.empty());
  ASSERT_EQ(built.model->machine->moving_links.size(), 2u) << "both plates are load cells";
  Simulation sim(built.model, std::move(built.state));
  const Model& m = sim.model();

  double worst = 0.0, peak = 0.0;
  double peak_push[2] = {0.0, 0.0};  // N
  long steps = 0, loaded_steps = 0;
  auto check = [&] {
    const Balance b = balance(sim);
    peak = std::max(peak, b.link_scale);
    // Stems push the bottom plate (link 0) down and the top plate (link 1) up.
    peak_push[0] = std::max(peak_push[0], -sim.link_loads()[0].force.z());
    peak_push[1] = std::max(peak_push[1], sim.link_loads()[1].force.z());
    if (b.link_scale > 0.0) {
      ++loaded_steps;
      const double error = (b.stems + b.links).norm() / b.link_scale;
      worst = std::max(worst, error);
      ASSERT_LE(error, 1e-9) << "t = " << sim.state().time << " s, stems " << b.stems.transpose()
                             << " N, links " << b.links.transpose() << " N";
    } else {
      // No contact: the joint forces alone, which cancel to round-off.
      double scale = 0.0;
      for (const Vec3& f : sim.state().force) scale += f.norm();
      ASSERT_LE(b.stems.norm(), 1e-12 * scale + 1e-300) << "t = " << sim.state().time;
    }
  };
  check();
  const long step_count = kSanitized ? 150 : static_cast<long>(m.duration / m.time_step);
  for (; steps < step_count; ++steps) {
    sim.step();
    check();
    if (HasFatalFailure()) return;
  }
  std::cout << "  " << steps << " steps, peak link load sum " << peak
            << " N, worst |sum stems + sum links| / sum |links| = " << worst << "\n";
  EXPECT_EQ(loaded_steps, steps + 1) << "the plates press the stems from the start";
  EXPECT_GT(peak, 1.0);
  // Both plates carry load: the stems pass the press force through to the bottom plate.
  EXPECT_GT(peak_push[0], 0.1);
  EXPECT_GT(peak_push[1], 0.1);
}

}  // namespace
}  // namespace stemsim::test
