// Analytic beam checks of the stem model (physics.md §1): cantilever tip deflection,
// axial stiffness, Euler buckling, for a wheat straw with >= 10 segments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "stems/stem_builder.hpp"
#include "wheat_fixture.hpp"

namespace stemsim {
namespace {

using test::single_stem;

/// Runs with strong global damping until the stem is at rest; returns the simulation.
std::unique_ptr<Simulation> settle(const Scenario& sc) {
  BuiltScenario built = build_scenario(sc);
  auto sim = std::make_unique<Simulation>(built.model, std::move(built.state));
  while (sim->state().time < sc.simulation.duration) sim->step();
  return sim;
}

/// World position of a point at a fraction of the stem's length.
Vec3 point_at(const Simulation& sim, double fraction) {
  const auto [segment, local] = stem_point_at(sim.model(), 0, fraction);
  return sim.state().position[segment] + sim.state().orientation[segment] * local;
}

// First-mode angular frequency of a clamped-free beam: damping 2*omega1 relaxes it quickly.
double cantilever_omega1(double length) {
  const double rho_a = test::kWallDensity * test::wheat_section().area();
  return 1.8751 * 1.8751 * std::sqrt(test::wheat_EI() / (rho_a * std::pow(length, 4)));
}

TEST(BeamStatics, CantileverTipDeflectionMatchesFL3Over3EI) {
  for (const int segments : {10, 20}) {
    const double L = 0.05, F = 0.01;  // m, N
    Scenario sc = single_stem(L, segments, 0.01);
    sc.stems[0].supports.push_back({0.0, SupportSpec::Type::Clamped});
    sc.stems[0].loads.push_back({1.0, Vec3(0, 0, -F)});
    sc.simulation.global_damping = 2.0 * cantilever_omega1(L);
    const auto sim = settle(sc);
    const double deflection = -point_at(*sim, 1.0).z();
    const double analytic = F * L * L * L / (3.0 * test::wheat_EI());
    std::printf("cantilever n=%d: tip deflection / (F L^3 / 3EI) = %.5f\n", segments,
                deflection / analytic);
    EXPECT_NEAR(deflection / analytic, 1.0, 0.02) << "segments " << segments;
  }
}

TEST(BeamStatics, AxialStiffnessIsEAOverL) {
  // Clamped at the start, pulled at the centre of the last segment: the rigid outer half of an
  // end segment carries no strain, so L is the distance from the clamp to the load.
  const int n = 10;
  const double L = 0.05, F = 5.0;
  Scenario sc = single_stem(L, n, 0.01);
  const double load_fraction = (n - 0.5) / n;
  sc.stems[0].supports.push_back({0.0, SupportSpec::Type::Clamped});
  sc.stems[0].loads.push_back({load_fraction, Vec3(F, 0, 0)});
  // Axial first mode omega = pi/2 sqrt(E/rho)/L.
  sc.simulation.global_damping =
      2.0 * 0.5 * std::numbers::pi * std::sqrt(test::kYoungs / test::kWallDensity) / L;
  const auto sim = settle(sc);
  const double extension = point_at(*sim, load_fraction).x() - load_fraction * L;
  const double stiffness = F / extension;
  const double analytic = test::wheat_EA() / (load_fraction * L);
  std::printf("axial stiffness / (EA/L) = %.5f\n", stiffness / analytic);
  EXPECT_NEAR(stiffness / analytic, 1.0, 0.01);
}

/// Lateral mid-span deflection of a pinned-sliding stem under axial compression P.
double midspan_deflection(double axial_load) {
  const double L = 0.1, lateral = 1e-3;  // m, N
  Scenario sc = single_stem(L, 20, 0.025);
  sc.stems[0].supports.push_back({0.0, SupportSpec::Type::Pinned});
  SupportSpec slide{1.0, SupportSpec::Type::Sliding};
  sc.stems[0].supports.push_back(slide);
  sc.stems[0].loads.push_back({1.0, Vec3(-axial_load, 0, 0)});
  sc.stems[0].loads.push_back({0.5, Vec3(0, 0, -lateral)});
  const double rho_a = test::kWallDensity * test::wheat_section().area();
  const double omega1 = std::pow(std::numbers::pi / L, 2) * std::sqrt(test::wheat_EI() / rho_a);
  sc.simulation.global_damping = 2.0 * omega1;
  const auto sim = settle(sc);
  return -point_at(*sim, 0.5).z();
}

TEST(BeamStatics, PinnedPinnedEulerBucklingLoad) {
  // Under axial compression P the lateral deflection grows as 1 / (1 - P/P_cr), so two static
  // solutions give P_cr = P d_P / (d_P - d_0) (physics.md §1: pi^2 E I / L^2).
  const double L = 0.1;
  const double euler = std::numbers::pi * std::numbers::pi * test::wheat_EI() / (L * L);
  const double P = 0.5 * euler;
  const double d0 = midspan_deflection(0.0);
  const double dP = midspan_deflection(P);
  ASSERT_GT(dP, d0);
  const double critical = P * dP / (dP - d0);
  std::printf("buckling load / (pi^2 EI / L^2) = %.5f\n", critical / euler);
  EXPECT_NEAR(critical / euler, 1.0, 0.05);
}

}  // namespace
}  // namespace stemsim
