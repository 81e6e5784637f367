// A stem end pressed into another stem's side at a slant is a potential (issue 10 item 5, "a
// law that never creates energy"; axis_quadrature.hpp, CapEndRate): with the history held
// (every location's d_max above what the contact reaches, so every point is on an elastic
// unloading branch), the forces and torques the contact puts on the end stem are minus the
// gradient of the stored contact energy. The reference is a central finite difference of the
// stored energy under rigid moves of the end stem, three translations and three rotations
// about its end, computed here; the solver's forces are read at each pose.
//
// The cap points facing the end blend the side stem alone taking the overlap (share c^2) with
// the series law, at weight (sin^2 theta + c^2) / 2: both depend on how the end points into the
// side, so without the blend's own forces (-dU/dc grad c, -dU/d sin^2 theta grad sin^2 theta)
// the stored energy changed without work, and a 40-straw bed gained 0.19 J on one such contact.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "plastic_fixture.hpp"

namespace stemsim {
namespace {

constexpr double kPi = std::numbers::pi;

struct Pose {
  double energy = 0.0;      // J, stored in the contacts
  Vec3 force = Vec3::Zero();   // N, on the end stem
  Vec3 torque = Vec3::Zero();  // N m, on the end stem about its free end
};

class CapBlendEnergy : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = test::load_scenario("tests/plastic/data/two-stems.yaml");
    built_ = build_scenario(scenario_);
    R_ = 0.5 * scenario_.stems[0].outer_diameter.nominal();
    L_ = scenario_.stems[0].length.nominal();
  }

  /// The side stem (id 1 - end_stem) along x through the origin; the end stem's +x end at
  /// (x_c, 0, h), the stem turned from the vertical by `tilt` towards lying along the side and
  /// by `roll` towards lying across it, then moved rigidly by `shift` and turned by `turn`
  /// about its end. d_max of every location: `held` (m).
  Pose at(int end_stem, double x_c, double h, double tilt, double roll, double held,
          const Vec3& shift, const Vec3& turn) const {
    State state = built_.state;
    const int side_stem = 1 - end_stem;
    const double z_end = end_stem == 1 ? 0.02 : 0.0, z_side = side_stem == 1 ? 0.02 : 0.0;
    test::place_stem_rigidly(*built_.model, state, side_stem, Quat::Identity(), Vec3(0, 0, -z_side));
    // R_y(90 deg - tilt) turns +x into (sin tilt, 0, -cos tilt): the +x end comes lowest.
    const Quat lean(Eigen::AngleAxisd(roll, Vec3::UnitX()) *
                    Eigen::AngleAxisd(0.5 * kPi - tilt, Vec3::UnitY()));
    const Vec3 end = Vec3(x_c, 0, h);
    test::place_stem_rigidly(*built_.model, state, end_stem, lean, end - lean * Vec3(0.5 * L_, 0, z_end));
    const double angle = turn.norm();
    const Quat spin = angle > 0.0 ? Quat(Eigen::AngleAxisd(angle, turn / angle)) : Quat::Identity();
    test::place_stem_rigidly(*built_.model, state, end_stem, spin, end - spin * end + shift);
    std::fill(state.d_max.begin(), state.d_max.end(), held);
    Simulation sim(built_.model, std::move(state));
    Pose p;
    p.energy = sim.state().energy.elastic_contacts;
    const Vec3 pivot = end + shift;
    const StemInfo& info = sim.model().stems.at(end_stem);
    for (int i = info.first_segment; i < info.first_segment + info.segment_count; ++i) {
      p.force += sim.state().force[i];
      p.torque += (sim.state().position[i] - pivot).cross(sim.state().force[i]) + sim.state().torque[i];
    }
    return p;
  }

  Scenario scenario_;
  BuiltScenario built_;
  double R_ = 0.0, L_ = 0.0;  // m
};

TEST_F(CapBlendEnergy, ASlantedEndIntoASideFeelsMinusTheGradientOfTheStoredEnergy) {
  const double reach = 2.0 * R_, delta = 0.3e-3, held = 0.33e-3;  // m
  const double du = 2e-7, dphi = 2e-5;                            // m, rad: the difference steps
  struct Slant {
    double x_c, tilt, roll;  // m, rad, rad
  };
  // Over the side (its foot slides along the side's axis), lying nearly across it, and past the
  // side's own end (the foot held at that end).
  constexpr double deg = kPi / 180;
  const std::array<Slant, 6> slants{{{0.0025, 30 * deg, 0.0},
                                     {0.0025, 0.0, 30 * deg},
                                     {0.0025, 45 * deg, 20 * deg},
                                     {0.0025, 70 * deg, 10 * deg},
                                     {0.0025, 5 * deg, 80 * deg},
                                     {0.5 * 0.05 + 0.4e-3, 20 * deg, 20 * deg}}};
  for (const int end_stem : {1, 0}) {
    for (const Slant& sl : slants) {
      const double h = reach - delta;
      const Pose p0 = at(end_stem, sl.x_c, h, sl.tilt, sl.roll, held, Vec3::Zero(), Vec3::Zero());
      ASSERT_GT(p0.energy, 0.0);
      ASSERT_GT(p0.force.norm(), 0.0);
      // Generalised forces: -dU/dx (translations) and -dU/dphi (rotations about the end).
      Vec3 fd_force, fd_torque;
      for (int k = 0; k < 3; ++k) {
        const Vec3 e = Vec3::Unit(k);
        const auto shifted = [&](double s) {
          return at(end_stem, sl.x_c, h, sl.tilt, sl.roll, held, s * du * e, Vec3::Zero()).energy;
        };
        const auto turned = [&](double s) {
          return at(end_stem, sl.x_c, h, sl.tilt, sl.roll, held, Vec3::Zero(), s * dphi * e).energy;
        };
        fd_force[k] = -(shifted(1.0) - shifted(-1.0)) / (2.0 * du);
        fd_torque[k] = -(turned(1.0) - turned(-1.0)) / (2.0 * dphi);
      }
      const double lever = reach;  // m: torques compared as forces at the scale of the contact
      const double scale = p0.force.norm() + p0.torque.norm() / lever;
      const double err = (p0.force - fd_force).norm() + (p0.torque - fd_torque).norm() / lever;
      std::printf("[measured] end stem %d at x %.4g mm, tilt %.0f roll %.0f deg: F (%.4g %.4g %.4g) N vs -dU/dx "
                  "(%.4g %.4g %.4g); T (%.3g %.3g %.3g) vs (%.3g %.3g %.3g) N m; mismatch %.2g %% "
                  "of |F| + |T|/D\n", end_stem, 1e3 * sl.x_c, sl.tilt * 180 / kPi, sl.roll * 180 / kPi,
                  p0.force.x(), p0.force.y(), p0.force.z(), fd_force.x(), fd_force.y(), fd_force.z(),
                  p0.torque.x(), p0.torque.y(), p0.torque.z(), fd_torque.x(), fd_torque.y(),
                  fd_torque.z(), 100.0 * err / scale);
      // Without the blend's own forces the mismatch was 2.6-13 % over the slants over the side.
      EXPECT_LT(err, 1e-3 * scale) << "end stem " << end_stem << " x " << sl.x_c << " tilt "
                                   << sl.tilt << " roll " << sl.roll;
    }
  }
}

}  // namespace
}  // namespace stemsim
