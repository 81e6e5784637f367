// Load-driven machine joints (README "Load-driven joints", issue 12 item 2): a joint whose
// profile is a constant force or a spring-damper moves its link with the link's URDF mass
// under the stems' load, gravity and that law, by the stems' velocity Verlet.
//
// Free plate (the straw lies 0.5 m below, no contact): references from the closed-form motion
// of a mass m: q = F t^2 / (2 m) (Verlet is exact for a constant force), the harmonic
// oscillator's period 2 pi sqrt(m/k) and energy, the damped oscillator's decay exp(-zeta
// omega t); a hinge's inertia about its axis (parallel axes) and gravity's torque; a mimic's
// inertia times its multiplier squared; hard stops, held motions, the stable-step term. Pressed bed: the plate comes to rest where the load cell carries the spring (or
// the force) and the plate's weight.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/input_error.hpp"
#include "load_driven_rig.hpp"
#include "model/machine_model.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

constexpr double kMass = 0.5;  // kg, the rig's top plate

#ifdef LOAD_DRIVEN_TESTS_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

class LoadDrivenJoint : public ::testing::Test {
 protected:
  std::unique_ptr<Simulation> make(const LoadDrivenRig& rig) {
    const auto urdf = dir_.write("press.urdf", load_driven_urdf(rig));
    const auto yaml = dir_.write("press.yaml", load_driven_scenario(rig, urdf.string()));
    BuiltScenario built = build_scenario(read_scenario(yaml));
    joint_ = built.model->machine->description.find_joint("top_plate_slide");
    return std::make_unique<Simulation>(built.model, std::move(built.state));
  }
  double q(const Simulation& s) const { return s.state().machine_position[joint_]; }
  double qdot(const Simulation& s) const { return s.state().machine_velocity[joint_]; }

  TempDir dir_{"load-driven"};
  int joint_ = -1;
};

TEST_F(LoadDrivenJoint, ConstantForceMovesTheMassAsFtSquaredOverTwoM) {
  for (const double g : {0.0, -9.81}) {
    LoadDrivenRig rig;
    rig.profile = "{type: force, force: 2.0}";
    rig.gravity = fmt::format("[0, 0, {}]", g);
    auto sim = make(rig);
    const double a = (2.0 + kMass * g) / kMass;  // m/s^2: the force and the plate's weight
    for (int n = 0; n < 2000; ++n) {
      sim->step();
      const double t = sim->state().time;
      const double expected = 0.5 * a * t * t;
      ASSERT_NEAR(q(*sim), expected, 1e-9 * std::abs(expected)) << "g " << g << ", t = " << t;
      ASSERT_NEAR(qdot(*sim), a * t, 1e-9 * std::abs(a * t)) << "g " << g << ", t = " << t;
    }
    // The link moves with its joint, and it is a load cell.
    const auto& machine = *sim->model().machine;
    const int top = machine.description.find_link("top_plate");
    EXPECT_NEAR(sim->link_poses()[top].translation().z(), 0.0035 + q(*sim), 1e-15);
    ASSERT_EQ(machine.moving_links.size(), 1u);
    EXPECT_EQ(machine.moving_links[0], top);
  }
}

TEST_F(LoadDrivenJoint, RevoluteJointTurnsWithTheInertiaAboutItsAxisAndTheTorqueOfGravity) {
  // An arm on a hinge about z: centre of mass 0.1 m out along x, I_zz 0.01 kg m^2 about it
  // (turned by the <inertial> origin's rpy about z, which leaves I_zz), mass 2 kg: I = 0.01 +
  // 2 * 0.1^2 = 0.03 kg m^2 about the hinge.
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="hinge">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0.7"/>
      <mass value="2"/>
      <inertia ixx="0.004" iyy="0.005" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="hinge" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
)";
  const double inertia = 0.01 + 2.0 * 0.1 * 0.1;
  LoadDrivenRig rig;
  rig.joint = "hinge";
  const auto urdf_file = dir_.write("hinge.urdf", urdf);
  for (const double g : {0.0, -9.81}) {
    rig.profile = "{type: force, force: 0.3}";  // N m
    rig.gravity = fmt::format("[0, {}, 0]", g);  // along y: a torque -0.1 m x 2 kg x g about z
    const auto yaml = dir_.write("hinge.yaml", load_driven_scenario(rig, urdf_file.string()));
    BuiltScenario built = build_scenario(read_scenario(yaml));
    const int hinge = built.model->machine->description.find_joint("hinge");
    EXPECT_DOUBLE_EQ(built.model->machine->joint_load[hinge]->inertia, inertia);
    Simulation sim(built.model, std::move(built.state));
    const double dt = sim.model().time_step;
    const double alpha = (0.3 + 0.1 * 2.0 * g) / inertia;  // rad/s^2 at the start
    sim.step();
    EXPECT_NEAR(sim.state().machine_position[hinge], 0.5 * alpha * dt * dt,
                1e-12 * std::abs(alpha) * dt * dt) << "g " << g;
    if (g == 0.0) {
      for (int n = 1; n < 1000; ++n) sim.step();
      const double t = sim.state().time;
      EXPECT_NEAR(sim.state().machine_position[hinge], 0.5 * alpha * t * t, 1e-9 * alpha * t * t);
    }
  }
}

TEST_F(LoadDrivenJoint, MimicsFollowAndAddTheirInertiaTimesTheMultiplierSquared) {
  // slide (1 kg) follows a constant force; jaw (3 kg) mimics it with multiplier -2, offset 1 mm:
  // generalized inertia 1 + (-2)^2 3 = 13 kg, and the jaw's weight (gravity along jaw's axis
  // x) pulls the slide by -2 m_jaw g. Limits without lower/upper (0, 0) are no stops.
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="mimic">
  <link name="base"/>
  <link name="slide"><inertial><mass value="1"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="jaw"><inertial><mass value="3"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="slide_joint" type="prismatic">
    <parent link="base"/><child link="slide"/><axis xyz="0 0 1"/>
    <limit effort="1" velocity="1"/>
  </joint>
  <joint name="jaw_joint" type="prismatic">
    <parent link="base"/><child link="jaw"/><axis xyz="1 0 0"/>
    <limit effort="1" velocity="1"/>
    <mimic joint="slide_joint" multiplier="-2" offset="0.001"/>
  </joint>
</robot>
)";
  LoadDrivenRig rig;
  rig.joint = "slide_joint";
  rig.profile = "{type: force, force: 26}";
  rig.gravity = "[0.5, 0, 0]";
  const auto urdf_file = dir_.write("mimic.urdf", urdf);
  const auto yaml = dir_.write("mimic.yaml", load_driven_scenario(rig, urdf_file.string()));
  BuiltScenario built = build_scenario(read_scenario(yaml));
  const MachineModel& machine = *built.model->machine;
  const int slide = machine.description.find_joint("slide_joint");
  const int jaw = machine.description.find_joint("jaw_joint");
  EXPECT_DOUBLE_EQ(machine.joint_load[slide]->inertia, 13.0);
  EXPECT_EQ(machine.moving_links.size(), 2u);  // both are load cells
  Simulation sim(built.model, std::move(built.state));
  const double a = (26.0 - 2.0 * 3.0 * 0.5) / 13.0;  // m/s^2
  for (int n = 0; n < 1000; ++n) sim.step();
  const double t = sim.state().time;
  EXPECT_NEAR(sim.state().machine_position[slide], 0.5 * a * t * t, 1e-9 * a * t * t);
  EXPECT_DOUBLE_EQ(sim.state().machine_position[jaw], -2.0 * sim.state().machine_position[slide] + 0.001);
  EXPECT_DOUBLE_EQ(sim.state().machine_velocity[jaw], -2.0 * sim.state().machine_velocity[slide]);
}

TEST_F(LoadDrivenJoint, HardStopAtTheUrdfLimitAndHeldPhasesHoldTheJoint) {
  LoadDrivenRig rig;
  rig.profile = "{type: force, force: -2.0}";  // down, to the lower limit
  rig.limit = "<limit lower=\"-0.001\" upper=\"0.05\" effort=\"1e4\" velocity=\"1\"/>";
  auto sim = make(rig);
  // Held: nothing moves, whatever the force.
  sim->set_motions_running(false);
  for (int n = 0; n < 100; ++n) sim->step();
  EXPECT_EQ(q(*sim), 0.0);
  EXPECT_EQ(qdot(*sim), 0.0);
  sim->set_motions_running(true);
  const double t0 = sim->state().time;
  // -0.001 m is reached at t = sqrt(2 * 0.001 m / 4 m/s^2) = 0.0224 s after the hold.
  for (int n = 0; n < 2000; ++n) {
    sim->step();
    const double t = sim->state().time - t0;
    ASSERT_NEAR(q(*sim), -2.0 * t * t, 1e-9 * 2.0 * t * t) << t;
  }
  for (int n = 0; n < 1000; ++n) sim->step();
  EXPECT_EQ(q(*sim), -0.001);
  EXPECT_EQ(qdot(*sim), 0.0);
}

/// Times (s) at which x(t) crosses 0 upwards, linearly interpolated between steps.
struct Crossings {
  std::vector<double> up;
  double last_x = 0.0, last_t = 0.0;
  bool started = false;
  void add(double t, double x) {
    if (started && last_x < 0.0 && x >= 0.0) up.push_back(last_t + (t - last_t) * (-last_x) / (x - last_x));
    last_x = x;
    last_t = t;
    started = true;
  }
};

TEST_F(LoadDrivenJoint, SpringOscillatesWithPeriodTwoPiSqrtMOverKAndKeepsItsEnergy) {
  const double k = 1.0e4, preload = 10.0;  // N/m, N: equilibrium q = 1 mm
  LoadDrivenRig rig;
  rig.profile = fmt::format("{{type: spring, k: {}, preload: {}}}", k, preload);
  rig.duration = 1.0;
  auto sim = make(rig);
  // The spring's stable step enters the limit only where it is the smallest (here the
  // straw's contact stiffness sets it): check the law's own term.
  const double spring_limit = 2.0 / std::sqrt(k / kMass);
  EXPECT_LE(sim->model().time_step_limit, spring_limit);
  const double q_eq = preload / k;
  const double e0 = 0.5 * k * q_eq * q_eq;  // J, at rest at q = 0
  const double period = 2.0 * std::numbers::pi * std::sqrt(kMass / k);
  Crossings crossings;
  double worst = 0.0;
  const int steps = static_cast<int>(2.2 * period / sim->model().time_step);
  for (int n = 0; n < steps; ++n) {
    sim->step();
    const double x = q(*sim) - q_eq;
    const double e = 0.5 * k * x * x + 0.5 * kMass * qdot(*sim) * qdot(*sim);
    worst = std::max(worst, std::abs(e - e0) / e0);
    crossings.add(sim->state().time, -x);  // -x rises first: from -q_eq through 0
  }
  ASSERT_GE(crossings.up.size(), 2u);
  const double measured = crossings.up[1] - crossings.up[0];
  EXPECT_NEAR(measured, period, 0.005 * period);
  EXPECT_LT(worst, 1e-4);
  RecordProperty("period_error", fmt::format("{:.3g}", measured / period - 1.0));
  RecordProperty("energy_error", fmt::format("{:.3g}", worst));
}

TEST_F(LoadDrivenJoint, DampedSpringDecaysAtTheAnalyticRate) {
  const double k = 1.0e4, preload = 10.0, c = 20.0;  // N/m, N, N s/m
  const double omega = std::sqrt(k / kMass);
  const double zeta = c / (2.0 * std::sqrt(k * kMass));  // 0.14
  LoadDrivenRig rig;
  rig.profile = fmt::format("{{type: spring, k: {}, damping: {}, preload: {}}}", k, c, preload);
  rig.duration = 1.0;
  auto sim = make(rig);
  const double q_eq = preload / k;
  // Peaks of |q - q_eq| (one per half period): successive ratio exp(-zeta omega T_d / 2).
  std::vector<double> peak_t, peak_x;
  double prev = 0.0, prev2 = 0.0, prev_t = 0.0;
  const double damped_period = 2.0 * std::numbers::pi / (omega * std::sqrt(1.0 - zeta * zeta));
  const int steps = static_cast<int>(2.6 * damped_period / sim->model().time_step);
  for (int n = 0; n < steps; ++n) {
    sim->step();
    const double x = std::abs(q(*sim) - q_eq);
    if (n >= 2 && prev > prev2 && prev >= x) {
      peak_t.push_back(prev_t);
      peak_x.push_back(prev);
    }
    prev2 = prev;
    prev = x;
    prev_t = sim->state().time;
  }
  ASSERT_GE(peak_x.size(), 4u);
  // From the first to the fourth peak: 1.5 damped periods.
  const double rate = std::log(peak_x[0] / peak_x[3]) / (peak_t[3] - peak_t[0]);  // 1/s
  EXPECT_NEAR(rate, zeta * omega, 0.01 * zeta * omega);
  EXPECT_NEAR(peak_t[3] - peak_t[0], 1.5 * damped_period, 0.005 * damped_period);
  RecordProperty("decay_rate_error", fmt::format("{:.3g}", rate / (zeta * omega) - 1.0));
}

TEST_F(LoadDrivenJoint, StiffSpringSetsTheStableTimeStep) {
  const double k = 1.0e10;  // N/m: 2 / sqrt(k / m) = 1.4e-5 s, below the straw's 2.4e-5 s
  LoadDrivenRig rig;
  rig.profile = fmt::format("{{type: spring, k: {}}}", k);
  rig.time_step = "auto";
  auto sim = make(rig);
  EXPECT_DOUBLE_EQ(sim->model().time_step_limit, 2.0 / std::sqrt(k / kMass));
  EXPECT_DOUBLE_EQ(sim->model().time_step, 0.3 * sim->model().time_step_limit);
  // Damping lowers it: 2/omega (sqrt(1 + zeta^2) - zeta).
  rig.profile = fmt::format("{{type: spring, k: {}, damping: {}}}", k, 2.0 * 0.5 * std::sqrt(k * kMass));
  sim = make(rig);
  EXPECT_DOUBLE_EQ(sim->model().time_step_limit,
                   2.0 / std::sqrt(k / kMass) * (std::sqrt(1.25) - 0.5));
  // Past the limit, an explicit step is refused.
  rig.time_step = "2.0e-5";
  rig.profile = fmt::format("{{type: spring, k: {}}}", k);
  const auto urdf = dir_.write("press.urdf", load_driven_urdf(rig));
  const auto yaml = dir_.write("press.yaml", load_driven_scenario(rig, urdf.string()));
  EXPECT_THROW(build_scenario(read_scenario(yaml)), InputError);
}

/// The plate at rest on the bed: mean over the last fifth of the run of the load cell's force
/// along z (N) and of the joint position (m) and velocity (m/s).
struct Rest {
  double load = 0.0, q = 0.0, qdot = 0.0, load_spread = 0.0;
};

TEST_F(LoadDrivenJoint, PlateOnASpringComesToRestWhereTheLoadCellCarriesTheSpringAndItsWeight) {
  struct Case {
    std::string profile;
    double k, preload, force;
  };
  // Spring pushing the plate down (preload -8 N) with damping, and a cylinder at -8 N.
  const std::vector<Case> cases = {{"{type: spring, k: 2000, damping: 40, preload: -8}", 2000, -8, 0},
                                   {"{type: force, force: -8}", 0, 0, -8}};
  for (const Case& c : cases) {
    LoadDrivenRig rig;
    rig.bed = true;
    rig.profile = c.profile;
    rig.gravity = "[0, 0, -9.81]";
    rig.time_step = "auto";
    const double duration = kSanitized ? 0.05 : 0.07;  // s; settled from about 0.04 s
    auto sim = make(rig);
    const int top_sensor = 0;
    Rest rest;
    int samples = 0;
    double lo = 1e300, hi = -1e300;
    while (sim->state().time < duration) {
      sim->step();
      if (sim->state().time < 0.8 * duration) continue;
      const double load = sim->link_loads()[top_sensor].force.z();
      rest.load += load;
      rest.q += q(*sim);
      rest.qdot += qdot(*sim);
      lo = std::min(lo, load);
      hi = std::max(hi, load);
      ++samples;
    }
    ASSERT_GT(samples, 10);
    rest.load /= samples;
    rest.q /= samples;
    rest.qdot /= samples;
    // At rest: load + (force + preload - k q) + m g = 0 along +z.
    const double carried = -(c.force + c.preload - c.k * rest.q) + kMass * 9.81;
    EXPECT_LT(rest.q, 0.0) << c.profile;  // pressed into the bed
    EXPECT_NEAR(rest.load, carried, 0.01 * std::abs(carried)) << c.profile << ", q = " << rest.q;
    EXPECT_LT(std::abs(rest.qdot), 1e-4) << c.profile;
    EXPECT_LT(hi - lo, 0.02 * std::abs(carried)) << c.profile;  // settled, not ringing
    RecordProperty(c.profile.substr(7, 6) + "_equilibrium_error",
                   fmt::format("{:.3g}", rest.load / carried - 1.0));
    std::printf("%s: rest at q = %.4g m, load cell %.6g N, spring/force + weight %.6g N (%.2e), "
                "spread %.3g N\n",
                c.profile.c_str(), rest.q, rest.load, carried, rest.load / carried - 1.0, hi - lo);
  }
}

}  // namespace
}  // namespace stemsim::test
