// An adaptive step never exceeds the stable limit of the state it steps (issue 13 item 2),
// checked at every step against a stiffness the test measures itself: K = -dF/dx by central
// differences of the forces a fresh evaluation of the perturbed state gives, one coordinate
// of one segment at a time (three translations, three rotations). With K positive
// semi-definite, omega_max^2 of M^-1 K is at most its trace, so dt <= 2 / sqrt(trace) is
// stable; and the largest diagonal quotient K_ii / M_ii is a lower bound on omega_max^2, so
// dt <= safety_factor * 2 / sqrt(max K_ii / M_ii) says the step keeps the stated margin.
// The hard cases: one straw pressed past d_touch into the densification branch (its tangent
// 100 times the initial one) and unloaded, and two crossed straws pressed on each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "contact_stage/contact_stage.hpp"
#include "repo_paths.hpp"
#include "sim/joint_forces.hpp"
#include "step_fixture.hpp"
#include "temp_dir.hpp"
#include "wheat_material.hpp"

namespace stemsim::test {
namespace {

struct MeasuredStiffness {
  double trace = 0.0;         // 1/s^2, sum of K_ii / M_ii
  double largest = 0.0;       // 1/s^2, max of K_ii / M_ii
};

/// Force or torque component `axis` on segment `s` of a fresh contact evaluation of `state`
/// (`stage` made for this state: no friction spring stretched yet) plus the joint springs.
double generalized_force(const Model& model, ContactStage& stage, State state, std::size_t s,
                         int axis, bool rotation, double amount) {
  if (rotation) {
    state.orientation[s] = (Eigen::AngleAxisd(amount, Vec3::Unit(axis)) * state.orientation[s]).normalized();
  } else {
    state.position[s][axis] += amount;
  }
  state = at_rest(std::move(state));
  StageTimer timer;
  stage.compute(model, state, timer, 0.0);
  std::vector<JointResult> joints;
  apply_joint_forces(model, state, joints);
  return rotation ? state.torque[s][axis] : state.force[s][axis];
}

MeasuredStiffness measure(const Model& model, const State& state) {
  MeasuredStiffness m;
  const double h = 1e-9, phi = 1e-7;  // m, rad
  const auto& seg = model.segments;
  const auto stage = make_contact_stage(model);
  for (std::size_t s = 0; s < seg.size(); ++s) {
    const Mat3 R = state.orientation[s].toRotationMatrix();
    const Mat3 inertia = R * seg.inertia_body[s].asDiagonal() * R.transpose();
    for (int axis = 0; axis < 3; ++axis) {
      const double k = -(generalized_force(model, *stage, state, s, axis, false, h) -
                         generalized_force(model, *stage, state, s, axis, false, -h)) / (2.0 * h);
      const double kr = -(generalized_force(model, *stage, state, s, axis, true, phi) -
                          generalized_force(model, *stage, state, s, axis, true, -phi)) / (2.0 * phi);
      for (const double q : {std::max(k, 0.0) / seg.mass[s], std::max(kr, 0.0) / inertia(axis, axis)}) {
        m.trace += q;
        m.largest = std::max(m.largest, q);
      }
    }
  }
  return m;
}

std::string press_yaml(bool crossed) {
  const std::string press = source_path("machines/plate-press").string();
  std::string s = "name: stable-limit\nmachine: " + press + "/plate-press.urdf\n" + R"(motion:
  - joint: top_plate_slide
    profile: {type: table, file: press.csv}
)" + wheat_materials_yaml() + R"(stems:
  - material: wheat
    count: 1
    length: 0.01
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 1
    placement: {type: line, start: [-0.005, 0, 0.00175], direction: [1, 0, 0]}
)";
  if (crossed)
    s += R"(  - material: wheat
    count: 1
    length: 0.01
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 1
    placement: {type: line, start: [0.001, -0.005, 0.00525], direction: [0, 1, 0]}
)";
  s += R"(simulation:
  duration: 0.2
  time_step: adaptive
  mass_scaling: 1.0e5
  gravity: [0, 0, -9.81]
output:
  every: 0.01
  vtk: false
)";
  return s;
}

void check_every_step(bool crossed) {
  TempDir dir("stable-limit");
  // One straw: the top plate (its face at 3.5 mm + position) presses it by 3.1 mm (1.55 mm a
  // side, past d_touch = 1.25 mm) and lifts off. Crossed: the upper straw on the lower one,
  // pressed by 2.6 mm over three contacts in series.
  dir.write("press.csv", crossed ? "time,position\n0,0.0036\n0.1,0.001\n0.2,0.0036\n"
                                 : "time,position\n0,0.0001\n0.1,-0.003\n0.2,0.0001\n");
  dir.write("press.yaml", press_yaml(crossed));
  const Scenario sc = read_scenario(dir / "press.yaml", {});
  const int every = kSanitized ? 40 : 1;  // steps between checks (every step in Release)
  double deepest = 1.0, stiffest = 0.0;   // m, 1/s^2: what the run went through
  long long checked = 0;
  int step = 0;
  const RunFigures f = run_figures(sc, [&](const Simulation& sim, const std::shared_ptr<Model>& model) {
    if (step++ % every != 0) return;
    const MeasuredStiffness m = measure(*model, sim.state());
    const double dt = sim.state().time_step;  // the step about to be taken from this state
    ASSERT_LE(dt, 2.0 / std::sqrt(m.trace)) << "t = " << sim.state().time;
    ASSERT_LE(dt, sc.simulation.safety_factor * 2.0 / std::sqrt(m.largest)) << "t = " << sim.state().time << " s: K_ii/M_ii up to " << m.largest
                                                                            << " 1/s^2, adaptive limit "
                                                                            << sim.state().stable_limit_now << " s";
    deepest = std::min(deepest, sim.state().machine_position[0]);
    stiffest = std::max(stiffest, m.largest);
    ++checked;
  });
  EXPECT_GT(checked * every, 500);  // steps the checks stand for
  // The run reached the stiff states it is about: K_zz / m of a 10 mm straw at its initial
  // tangent (k_e = 9e6 N/m^2 over 10 mm, mass scaling 1e6) is 9e4 / (1.5e-5 x 1e5) = 6e4 1/s^2.
  const double initial = 9.0e6 * 0.01 / (1500 * M_PI / 4 * (0.0035 * 0.0035 - 0.0025 * 0.0025) * 0.01 * 1e5);
  EXPECT_GT(stiffest, (crossed ? 2.0 : 20.0) * initial);
  EXPECT_LT(f.shortest, 0.75 * f.longest);  // the step followed the stiffening
  std::printf("%s: %lld checks, %lld steps of %.3g-%.3g s, stiffest K/m %.3g 1/s^2 (%.0f x the "
              "initial tangent's), closest plate face at %.3g mm\n",
              crossed ? "crossed" : "single", checked, f.steps, f.shortest, f.longest, stiffest,
              stiffest / initial, 1e3 * deepest + 3.5);
}

TEST(AdaptiveStableLimit, OneStrawPressedIntoDensificationAndUnloaded) { check_every_step(false); }

TEST(AdaptiveStableLimit, TwoCrossedStrawsPressedOnEachOther) { check_every_step(true); }

}  // namespace
}  // namespace stemsim::test
