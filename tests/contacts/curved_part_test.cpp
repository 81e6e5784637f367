// Curved machine parts (physics.md §2 "Contact geometry", "Plasticity"): a faceted cylinder
// pressed across a held straw, a straw held on a faceted roller that slides along its axis,
// and one lying along a roller that turns, stepped through time with the real Simulation
// (scenario + URDF + OBJ written here; the part is the load cell of a prismatic or revolute
// joint driven by a `ramp` profile, held with Simulation::set_motions_running(false)).
//
// Reference (computed here, not by the contact code): along the actual axis of every straw
// segment (positions and orientations read from the state, so any deflection of the straw is
// in it) a fine midpoint rule sums f_v(d(s)) times the share of the point force along z,
// d(s) = R_straw - (distance from the axis point to the faceted cylinder's surface), the
// distance computed exactly from the facet geometry: the cylinder is a prism along y whose
// cross-section is the regular polygon of the OBJ written here, so the distance is the 2D
// distance to the nearest polygon edge (a face, or its end vertex: the ridge between two
// facets). The point force pushes the straw along the line from that closest point to the axis
// point; the part's load cell feels the opposite. The facets are not negligible: the sagitta
// R (1 - cos(pi / 256)) is 0.15 / 0.38 / 1.5 um for R 2 / 5 / 20 mm, 7.5 % of a 20 um overlap
// on the 20 mm cylinder, so the analytic circle would not do as a reference.
//
// The virgin curves: the shipped machines/plate-press/wheat-steel.yaml law (yields at
// f_y = 600 N/m, d ~ 67 um; its values taken from the law built from that file, as the plastic
// tests do) and a straight table 9e6 d N/m that never yields within the test (f computed here).
// Monotone loading never lowers d at any point of the straw (d(s) grows everywhere as the
// part comes down), so every point must be on the virgin curve.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "contact/plastic_law.hpp"
#include "geometry/triangle_mesh.hpp"
#include "model/machine_model.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

namespace stemsim::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStrawRadius = 1.75e-3;  // m, D 3.5 mm
constexpr double kWall = 0.5e-3;          // m
constexpr double kSegment = 5.0e-3;       // m, segment length
constexpr int kSides = 256;               // facets around the cylinder

/// The straight table law (plate_rig.hpp style): f = 9e6 d N/m up to 1 mm, elastic there.
const std::string kStraightLaw =
    "{model: plastic, loading: {table: {deformation: [0, 1.0e-3], force_per_length: [0, 9000]}}}";
constexpr double kStraightKe = 9.0e6;  // N/m^2

std::string shipped_law() {
  return fmt::format("{{params: {}}}",
                     (source_dir() / "machines/plate-press/wheat-steel.yaml").string());
}

// ---------------------------------------------------------------------------------------------
// The faceted cylinder: axis along y, `rings` bands along its length, `sides` facets around.
// Cross-section vertices at the angles psi0 + 2 pi j / sides in the xz plane (z up).

struct Facets {
  double radius = 0.0;  // m, circumscribed (vertices on the circle)
  int sides = kSides;
  double psi0 = 0.0;  // rad, angle of one vertex in the xz plane

  Eigen::Vector2d vertex(int j) const {
    const double a = psi0 + 2.0 * kPi * j / sides;
    return radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  /// Distance (m) from a point (x, z) outside the polygon, relative to the axis, to the
  /// polygon, and the unit direction from the closest point to the point.
  double distance(const Eigen::Vector2d& p, Eigen::Vector2d& direction) const {
    const double step = 2.0 * kPi / sides;
    const int j0 = static_cast<int>(std::floor((std::atan2(p.y(), p.x()) - psi0) / step));
    double best = 1e300;
    for (int j = j0 - 2; j <= j0 + 2; ++j) {
      const Eigen::Vector2d a = vertex(j), b = vertex(j + 1);
      const Eigen::Vector2d ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const Eigen::Vector2d c = a + t * ab;
      const double dist = (p - c).norm();
      if (dist < best) {
        best = dist;
        direction = (p - c) / dist;
      }
    }
    return best;
  }
};

/// OBJ of the faceted cylinder, the same topology as make_cylinder_mesh (side rectangles split
/// along a diagonal, caps as fans), mapped so that its axis is along y; `rings` bands along y.
void write_cylinder_obj(const std::filesystem::path& file, const Facets& f, double half_length,
                        int rings) {
  std::ostringstream obj;
  obj.precision(17);
  // Local frame of make_cylinder_mesh (axis z, ring angle phi); world = (x, z_local, -y_local),
  // a proper rotation: a vertex at phi lies at the xz angle -phi, so phi = -psi.
  // Ascending phi (the outward winding of make_cylinder_mesh) is descending psi: vertex k at
  // psi = psi0 - 2 pi k / sides, one of the polygon's vertices.
  for (int r = 0; r <= rings; ++r) {
    const double y = -half_length + 2.0 * half_length * r / rings;
    for (int k = 0; k < f.sides; ++k) {
      const double phi = -f.psi0 + 2.0 * kPi * k / f.sides;
      obj << "v " << f.radius * std::cos(phi) << " " << y << " " << -f.radius * std::sin(phi)
          << "\n";
    }
  }
  const int bottom = (rings + 1) * f.sides + 1;  // 1-based OBJ indices
  const int top = bottom + 1;
  obj << "v 0 " << -half_length << " 0\nv 0 " << half_length << " 0\n";
  auto v = [&](int r, int k) { return 1 + r * f.sides + (k % f.sides); };
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < f.sides; ++k) {
      const int b0 = v(r, k), b1 = v(r, k + 1), t0 = v(r + 1, k), t1 = v(r + 1, k + 1);
      obj << "f " << b0 << " " << b1 << " " << t1 << "\n";
      obj << "f " << b0 << " " << t1 << " " << t0 << "\n";
    }
  }
  for (int k = 0; k < f.sides; ++k) {
    obj << "f " << bottom << " " << v(0, k + 1) << " " << v(0, k) << "\n";
    obj << "f " << top << " " << v(rings, k) << " " << v(rings, k + 1) << "\n";
  }
  write_text(file, obj.str());
}

// ---------------------------------------------------------------------------------------------
// The rig: one moving link "part" (the OBJ) on a prismatic joint along `axis`, its origin at
// `origin`; one straw clamped at every segment centre (held: it barely moves, and what it
// moves is measured).

struct RigSpec {
  std::string law;
  Facets facets;
  double half_length = 0.01;  // m, of the cylinder
  int rings = 1;
  Vec3 origin = Vec3::Zero();           // m, cylinder axis point at joint position 0
  Vec3 joint_axis = Vec3::UnitZ();
  bool revolute = false;     // the part turns about joint_axis (only UnitY here) through origin
  double velocity = 0.0;     // m/s along joint_axis, or rad/s about it
  double start_time = 0.0;   // s
  int segments = 7;
  Vec3 straw_start = Vec3::Zero();
  Vec3 straw_direction = Vec3::UnitX();
  double mass_scaling = 100.0;
  double global_damping = 200.0;  // 1/s
};

class Rig {
 public:
  explicit Rig(const RigSpec& spec) : spec_(spec), dir_("curved-part") {
    write_cylinder_obj(dir_ / "part.obj", spec.facets, spec.half_length, spec.rings);
    write_text(dir_ / "part.urdf",
               fmt::format(R"(<?xml version="1.0"?>
<robot name="curved-part">
  <link name="frame"/>
  <link name="part">
    <collision><geometry><mesh filename="part.obj"/></geometry></collision>
  </link>
  <joint name="slide" type="{}">
    <parent link="frame"/>
    <child link="part"/>
    <origin xyz="{:.17g} {:.17g} {:.17g}" rpy="0 0 0"/>
    <axis xyz="{:.17g} {:.17g} {:.17g}"/>
    <limit lower="-10" upper="10" effort="1" velocity="1"/>
  </joint>
</robot>
)",
                           spec.revolute ? "revolute" : "prismatic", spec.origin.x(),
                           spec.origin.y(), spec.origin.z(), spec.joint_axis.x(),
                           spec.joint_axis.y(), spec.joint_axis.z()));
    std::string supports;
    for (int k = 0; k < spec.segments; ++k)
      supports += fmt::format("{}{{at: {:.17g}, type: clamped}}", k ? ", " : "",
                              (k + 0.5) / spec.segments);
    write_text(dir_ / "scenario.yaml",
               fmt::format(R"(name: curved-part
machine: part.urdf
motion:
  - joint: slide
    profile: {{type: ramp, velocity: {v:.17g}, start_time: {t0:.17g}}}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact: {{steel: {law}}}
stems:
  - material: wheat
    length: {length:.17g}
    outer_diameter: {d:.17g}
    wall_thickness: {t:.17g}
    segments: {n}
    placement: {{type: line, start: [{sx:.17g}, {sy:.17g}, {sz:.17g}],
                direction: [{dx:.17g}, {dy:.17g}, {dz:.17g}]}}
    supports: [{supports}]
simulation:
  duration: 1.0
  time_step: auto
  mass_scaling: {ms:.17g}
  global_damping: {gd:.17g}
  gravity: [0, 0, 0]
output:
  vtk: false
)",
                           fmt::arg("v", spec.velocity), fmt::arg("t0", spec.start_time),
                           fmt::arg("law", spec.law), fmt::arg("length", spec.segments * kSegment),
                           fmt::arg("d", 2.0 * kStrawRadius), fmt::arg("t", kWall),
                           fmt::arg("n", spec.segments), fmt::arg("sx", spec.straw_start.x()),
                           fmt::arg("sy", spec.straw_start.y()), fmt::arg("sz", spec.straw_start.z()),
                           fmt::arg("dx", spec.straw_direction.x()),
                           fmt::arg("dy", spec.straw_direction.y()),
                           fmt::arg("dz", spec.straw_direction.z()), fmt::arg("supports", supports),
                           fmt::arg("ms", spec.mass_scaling), fmt::arg("gd", spec.global_damping)));
    scenario_ = read_scenario(dir_ / "scenario.yaml");
    BuiltScenario built = build_scenario(scenario_);
    const MaterialSpec& m = scenario_.materials.at("wheat");
    law_ = std::make_unique<PlasticLaw>(m.contact.at("steel"),
                                        StemSection{2.0 * kStrawRadius, kWall}, m);
    // The mesh the solver loaded is the polygon the reference uses: every side vertex lies on
    // a vertex of `facets` (link frame = world frame at joint position 0), to the float
    // precision the mesh loader keeps (measured 5.8e-8 R; a polygon turned the wrong way would
    // be off by up to half a facet, 1.2e-2 R).
    const auto& machine = *built.model->machine;
    const TriangleMesh& mesh = *machine.link_mesh.at(machine.moving_links.at(0));
    EXPECT_EQ(mesh.triangle_count(), 2 * spec.facets.sides * (spec.rings + 1));
    double off = 0.0;
    for (const Vec3& v : mesh.vertices()) {
      const Eigen::Vector2d p(v.x(), v.z());
      if (p.norm() < 0.5 * spec.facets.radius) continue;  // a cap's centre
      const double step = 2.0 * kPi / spec.facets.sides;
      const int j = static_cast<int>(std::lround((std::atan2(p.y(), p.x()) - spec.facets.psi0) / step));
      off = std::max(off, (p - spec.facets.vertex(j)).norm());
    }
    EXPECT_LT(off, 1e-6 * spec.facets.radius) << "the OBJ is not the reference's polygon";
    start_position_ = built.state.position;
    start_orientation_ = built.state.orientation;
    sim_ = std::make_unique<Simulation>(built.model, std::move(built.state));
  }

  Simulation& sim() { return *sim_; }
  const PlasticCurveSet& curves() const { return law_->curves(false); }
  double joint_position() const { return sim_->state().machine_position.at(0); }
  /// The cylinder's axis point now (m).
  Vec3 axis_point() const {
    return spec_.revolute ? spec_.origin : spec_.origin + joint_position() * spec_.joint_axis;
  }
  /// The part's cross-section now: a turn q about +y takes the xz angle a to a - q.
  Facets facets() const {
    Facets f = spec_.facets;
    if (spec_.revolute) f.psi0 -= joint_position();
    return f;
  }
  /// Load cell of the part: the force the straw exerts on it (N).
  Vec3 load() const { return sim_->link_loads().at(0).force; }

  /// The reference of the header comment at the current state: the force on the part (N),
  /// with the law `f(d, d_max)` (N/m). `d_max` is d itself (monotone loading: the virgin
  /// curve), or with `since_start` the larger of d and the deformation the same straw point had
  /// at t = 0 against the part where it is now (the roller test: the straw is placed
  /// overlapping and then pushed back a fraction of a micrometre by the contact, so its points
  /// sit a little below their d_max; the part is a prism along y, so its motion along y does
  /// not change that start value).
  Vec3 reference(const std::function<double(double, double)>& f, int points_per_segment = 20000,
                 bool since_start = false) const {
    const State& s = sim_->state();
    const Model& m = sim_->model();
    const Vec3 c = axis_point();
    const Facets facets_now = facets();
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < s.position.size(); ++i) {
      const double h = m.segments.half_length[i];
      const Vec3 e = s.orientation[i] * Vec3::UnitX();
      const Vec3 e0 = start_orientation_[i] * Vec3::UnitX();
      const double ds = 2.0 * h / points_per_segment;
      for (int k = 0; k < points_per_segment; ++k) {
        const double along = -h + (k + 0.5) * ds;
        const Vec3 a = s.position[i] + along * e - c;
        Eigen::Vector2d n;
        const double dist = facets_now.distance(Eigen::Vector2d(a.x(), a.z()), n);
        const double d = m.segments.radius[i] - dist;
        if (d <= 0.0) continue;
        double d_max = d;
        if (since_start) {  // (a part that slides along y: the start section is facets_now)
          const Vec3 a0 = start_position_[i] + along * e0 - c;
          Eigen::Vector2d n0;
          d_max = std::max(d, m.segments.radius[i] -
                                  spec_.facets.distance(Eigen::Vector2d(a0.x(), a0.z()), n0));
        }
        // The straw is pushed along +n (xz plane); the part feels -f n.
        sum -= f(d, d_max) * ds * Vec3(n.x(), 0.0, n.y());
      }
    }
    return sum;
  }

  /// Largest displacement (m) of a straw segment centre from its start.
  double straw_motion(const std::vector<Vec3>& start) const {
    double worst = 0.0;
    for (std::size_t i = 0; i < start.size(); ++i)
      worst = std::max(worst, (sim_->state().position[i] - start[i]).norm());
    return worst;
  }

 private:
  RigSpec spec_;
  TempDir dir_;
  Scenario scenario_;
  std::unique_ptr<PlasticLaw> law_;
  std::unique_ptr<Simulation> sim_;
  std::vector<Vec3> start_position_;
  std::vector<Quat> start_orientation_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------------------------------------
// 1. A cylinder nose (axis along y, 256 facets, a vertex ridge lowest) of radius 2, 5 and
// 20 mm pressed down at 10 mm/s across a straw along x (7 segments of 5 mm, nose over the
// centre of the middle one, or 8 segments, nose over the joint between the middle two),
// clamped at every segment centre (it moves by at most 1.4 um under 20 N; that motion is in
// the reference). At each overlap the nose stops (the ramp is held) for 4 ms, long enough for
// the straw's motion to die out (mass scaling 1000 sets the time step; global damping
// 200 1/s and the joints' damping): the force is read at rest, where the contact damping
// c d_dot is zero, and checked to be stationary (change over the last half of the hold
// < 1e-3, 10x below the tolerance; measured <= 4.4e-4, on the yielding law at 20 um, whose
// contact damping (restitution 0.5) carried +120 % of the force while moving) with a kinetic
// energy below 1e-6 of the contact's elastic energy (measured <= 5e-8). A slower schedule
// (5 mm/s, mass scaling 100, 10 ms holds) gave the same F / integral within 0.01 % of F. Loading is
// monotone: the nose only goes down. The force while still moving, just before each hold,
// is printed too (the contact damping's share at 10 mm/s).

struct NoseCase {
  bool over_joint;
  bool yielding;  // the shipped wheat-steel law, else the straight table
};

/// Worst |F / integral - 1| over the cases and overlaps for one nose radius (m).
double press_nose(double nose_radius) {
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<double> overlaps = {20e-6, 50e-6, 100e-6, 200e-6, 300e-6, 400e-6};  // m, nominal
  std::vector<NoseCase> cases;
  for (const bool joint : {false, true})
    for (const bool yielding : {true, false}) cases.push_back({joint, yielding});
  if (kSanitized) {  // ~35x slower: the yielding law over the joint, two overlaps
    cases = {{true, true}};
    overlaps = {20e-6, 100e-6};
  }
  constexpr double kGap = 10e-6;    // m, nose above the straw at the start
  constexpr double kSpeed = 10e-3;  // m/s
  constexpr double kHold = 4e-3;    // s
  double worst = 0.0;
  long steps = 0;
  for (const NoseCase& c : cases) {
    SCOPED_TRACE(fmt::format("nose R {} mm, over the {}, {} law", 1e3 * nose_radius,
                             c.over_joint ? "joint" : "segment centre",
                             c.yielding ? "wheat-steel" : "straight"));
    RigSpec spec;
    spec.law = c.yielding ? shipped_law() : kStraightLaw;
    spec.facets.radius = nose_radius;
    spec.facets.psi0 = -0.5 * kPi;  // a vertex lowest
    spec.half_length = 0.01;
    spec.rings = 1;
    spec.origin = Vec3(0, 0, kStrawRadius + nose_radius + kGap);
    spec.velocity = -kSpeed;
    spec.segments = c.over_joint ? 8 : 7;
    spec.straw_start = Vec3(-0.5 * spec.segments * kSegment, 0, 0);
    spec.mass_scaling = 1000.0;
    Rig rig(spec);
    Simulation& sim = rig.sim();
    const double dt = sim.model().time_step;
    std::vector<Vec3> start = sim.state().position;
    std::function<double(double, double)> f_v;
    if (c.yielding) {
      const PlasticCurveSet& curves = rig.curves();
      f_v = [&curves](double d, double) { return curves.force(d, 0.0); };
    } else {
      f_v = [](double d, double) { return kStraightKe * d; };
    }
    const int hold_steps = static_cast<int>(kHold / dt);
    for (const double target : overlaps) {
      // Nominal overlap: lowest vertex below the straw's top.
      auto overlap = [&] { return -rig.joint_position() - kGap; };
      sim.set_motions_running(true);
      while (overlap() < target) sim.step(), ++steps;
      const double moving_force = rig.load().z();
      sim.set_motions_running(false);
      double half_hold_force = 0.0;
      for (int i = 0; i < hold_steps; ++i) {
        sim.step();
        if (i == hold_steps / 2) half_hold_force = rig.load().z();
      }
      steps += hold_steps;
      const double force = rig.load().z();
      const Vec3 ref = rig.reference(f_v, 10000);
      const double rel = force / ref.z() - 1.0;
      const double drift = std::abs(force / half_hold_force - 1.0);
      const EnergyLedger& e = sim.state().energy;
      worst = std::max(worst, std::abs(rel));
      std::printf("[measured] nose R %4.1f mm, %-6s, %-11s, overlap %5.1f um: F %.6g N, "
                  "integral %.6g N, F/int - 1 = %+.4f %% (moving: %+.2f %%), |Fx| %.1g N, "
                  "straw moved %.3g um, hold drift %.0e, KE/elastic %.0e\n",
                  1e3 * nose_radius, c.over_joint ? "joint" : "centre",
                  c.yielding ? "wheat-steel" : "straight", 1e6 * overlap(), force, ref.z(),
                  100.0 * rel, 100.0 * (moving_force / ref.z() - 1.0), std::abs(rig.load().x()),
                  1e6 * rig.straw_motion(start), drift,
                  e.kinetic / std::max(e.elastic_contacts, 1e-300));
      EXPECT_NEAR(rel, 0.0, 0.01) << "overlap " << 1e6 * target << " um: F " << force
                                  << " N, integral " << ref.z() << " N";
      EXPECT_LT(drift, 1e-3) << "not at rest";
      EXPECT_LT(e.kinetic, 1e-6 * e.elastic_contacts) << "not quasi-static";
    }
    if (&c == &cases.front()) std::printf("[measured] time step %.3g s\n", dt);
  }
  std::printf("[measured] nose R %.1f mm: worst |F / integral - 1| = %.4f %% over %zu cases x "
              "%zu overlaps, %ld steps, %.1f s\n",
              1e3 * nose_radius, 100.0 * worst, cases.size(), overlaps.size(), steps,
              seconds_since(t_start));
  return worst;
}

TEST(CurvedPart, CylinderNoseAcrossAHeldStraw_R2mm) { EXPECT_LT(press_nose(2e-3), 0.01); }
TEST(CurvedPart, CylinderNoseAcrossAHeldStraw_R5mm) { EXPECT_LT(press_nose(5e-3), 0.01); }
TEST(CurvedPart, CylinderNoseAcrossAHeldStraw_R20mm) { EXPECT_LT(press_nose(20e-3), 0.01); }

// ---------------------------------------------------------------------------------------------
// 2. A straw held at a constant overlap of 0.2 mm on a faceted roller (R 20 mm, 256 facets,
// 20 bands along its 60 mm length: a CAD-like mesh whose triangle edges, rings and diagonals,
// pass under the straw) while the roller slides 3.5 mm along its own axis at 0.1 m/s: the
// geometry the straw sees does not change, so neither may the force. Two layouts: the straw
// across the roller (along x, a short chord over the top) and the straw lying along the roller
// (along y, a line contact over its whole 15 mm), each with a ridge between two facets on top
// and with a facet's centre on top. The straw is placed overlapping at t = 0 and left to settle
// for 10 ms before the roller moves (mass scaling 1000, global damping 200 1/s); it is
// clamped at every segment centre. Nothing moves normal to the contact, so the contact
// damping does not act; a band passes every 30 ms, far slower than the held straw's
// vibration (~2.6 kHz). Sampled every 20 steps: the ripple max/min - 1, and the force against
// the integral every 1000 steps. Measured: ripple <= 1e-6 in every case; F against the
// integral within 0.005 % except the shipped law across the roller, 0.41 % (ridge) and
// 0.37 % (facet) above it: the straw is pushed back ~0.1 um after it was placed, so its chord
// unloads a little from d_max, and the solver's d_max, linear between history nodes (12 per
// segment, automatic), lies below the concave chord profile between nodes, so it unloads
// less than the reference's exact d_max; with history_stations: 32 it is 0.12 % / 0.13 %.

struct RollerCase {
  bool along;  // straw along the roller axis, else across it
  bool ridge_on_top;
  bool yielding;
};

/// Runs the cases of one layout (straw along the roller's axis, or across it).
void slide_roller(bool along) {
  const auto t_start = std::chrono::steady_clock::now();
  constexpr double kRoller = 20e-3;     // m
  constexpr double kOverlap = 0.2e-3;   // m, nominal: roller's top vertex or facet to straw
  constexpr double kSettle = 10e-3;     // s
  constexpr double kSpeed = 0.1;        // m/s along y
  const double travel = kSanitized ? 1e-3 : 3.5e-3;  // m (bands every 3 mm)
  std::vector<RollerCase> cases;
  for (const bool ridge : {true, false})
    for (const bool yielding : {true, false}) cases.push_back({along, ridge, yielding});
  if (kSanitized) cases = {{along, true, true}};  // ~35x slower: the yielding law, a ridge on top
  for (const RollerCase& c : cases) {
    const std::string name =
        fmt::format("straw {} the roller, {} on top, {} law", c.along ? "along" : "across",
                    c.ridge_on_top ? "ridge" : "facet", c.yielding ? "wheat-steel" : "straight");
    SCOPED_TRACE(name);
    RigSpec spec;
    spec.law = c.yielding ? shipped_law() : kStraightLaw;
    spec.facets.radius = kRoller;
    const double half_facet = kPi / kSides;
    spec.facets.psi0 = 0.5 * kPi + (c.ridge_on_top ? 0.0 : half_facet);
    const double top = c.ridge_on_top ? kRoller : kRoller * std::cos(half_facet);  // m
    spec.half_length = 0.03;
    spec.rings = 20;
    spec.origin = Vec3(0, 0, -(top + kStrawRadius - kOverlap));  // straw axis at z = 0
    spec.joint_axis = Vec3::UnitY();
    spec.velocity = kSpeed;
    spec.start_time = kSettle;
    spec.mass_scaling = 1000.0;
    if (c.along) {
      spec.segments = 3;
      spec.straw_direction = Vec3::UnitY();
      spec.straw_start = Vec3(0, -0.5 * spec.segments * kSegment - 0.4e-3, 0);  // off the bands
    } else {
      spec.segments = 5;
      spec.straw_direction = Vec3::UnitX();
      spec.straw_start = Vec3(-0.5 * spec.segments * kSegment, 0.4e-3, 0);
    }
    Rig rig(spec);
    Simulation& sim = rig.sim();
    const double dt = sim.model().time_step;
    std::function<double(double, double)> f_v;
    if (c.yielding) {
      const PlasticCurveSet& curves = rig.curves();
      f_v = [&curves](double d, double d_max) { return curves.force(d, d_max); };
    } else {
      f_v = [](double d, double) { return kStraightKe * d; };
    }
    while (sim.state().time < kSettle) sim.step();
    const double y0 = rig.joint_position();
    double lo = 1e300, hi = -1e300, y_lo = 0.0, y_hi = 0.0;
    double worst_ref = 0.0;
    int samples = 0;
    for (int i = 0; rig.joint_position() - y0 < travel; ++i) {
      sim.step();
      if (i % 20) continue;
      const double force = -rig.load().z();  // the straw pushes the roller down
      ++samples;
      if (force < lo) lo = force, y_lo = rig.joint_position();
      if (force > hi) hi = force, y_hi = rig.joint_position();
      if (samples % 50 == 1) {  // against the integral now and then
        const double ref = -rig.reference(f_v, 4000, true).z();
        worst_ref = std::max(worst_ref, std::abs(force / ref - 1.0));
      }
    }
    const double ref = -rig.reference(f_v, 20000, true).z();
    const double ripple = hi / lo - 1.0;
    std::printf("[measured] %s: %d samples over %.1f mm (dt %.3g s): F %.6g..%.6g N (min at "
                "y %.3f mm, max at %.3f mm), ripple max/min - 1 = %.4f %%, integral %.6g N, "
                "worst |F/int - 1| at the checks %.4f %%, KE %.2g J\n",
                name.c_str(), samples, 1e3 * travel, dt, lo, hi, 1e3 * (y_lo - y0),
                1e3 * (y_hi - y0), 100.0 * ripple, ref, 100.0 * worst_ref,
                sim.state().energy.kinetic);
    EXPECT_LT(ripple, 0.01);
    EXPECT_LT(worst_ref, 0.01);
  }
  std::printf("[measured] roller ripple test, straw %s the roller: %.1f s\n",
              along ? "along" : "across", seconds_since(t_start));
}

TEST(CurvedPart, StrawSlidingAlongARollerSeesNoRipple_Across) { slide_roller(false); }
TEST(CurvedPart, StrawSlidingAlongARollerSeesNoRipple_Along) { slide_roller(true); }

// ---------------------------------------------------------------------------------------------
// 2b. The facets rolling under a straw: the straw lies along the axis of the same roller
// (R 20 mm, 256 facets), which turns by two facets at 1 rad/s (20 mm/s at its surface; no
// friction, so only the shape matters). A faceted roller is not round: the overlap over a ridge
// exceeds the overlap over a facet's centre by the sagitta R (1 - cos(pi / 256)) = 1.5 um, so
// the force has a true geometric ripple (0.76 % at 0.2 mm with the straight law, 3.9 % at
// 40 um with the shipped law). The force must follow the integral over the facets at every
// sample (within 1 %), and its ripple relative to the integral's (F / integral, max / min - 1)
// stay below 1 %: a ridge crossing the line contact (two facets' triangles the same distance
// away) may not add or drop force. Laws without history on this path: the straight table at
// 0.2 mm, the shipped wheat-steel law at 40 um (below its 60 um elastic limit, so the virgin
// curve both ways).
// Quasi-static: the passing facets move the surface normal to the straw at up to ~0.1 mm/s
// per rad/s, and the shipped law's dashpot (restitution 0.5; the straight table has no
// damping block) adds c d_dot. Measured: F / integral 0.9862..1.0139 at 5 rad/s,
// 0.9972..1.0028 at 1 rad/s (the deviation scales with the speed: damping, not geometry);
// the straight law stays within 1e-5 at both.

TEST(CurvedPart, StrawAlongATurningRollerFollowsItsFacets) {
  const auto t_start = std::chrono::steady_clock::now();
  constexpr double kRoller = 20e-3;  // m
  constexpr double kSettle = 10e-3;  // s
  constexpr double kOmega = 1.0;     // rad/s
  const double turn = (kSanitized ? 0.5 : 2.0) * 2.0 * kPi / kSides;  // rad (sanitizers: 1/2)
  struct Case {
    bool yielding;
    double overlap;  // m, nominal: over a ridge on top
  };
  std::vector<Case> cases = {{false, 0.2e-3}, {true, 40e-6}};
  if (kSanitized) cases.pop_back();
  for (const Case& c : cases) {
    const std::string name = fmt::format("{} law, overlap {} um over a ridge",
                                         c.yielding ? "wheat-steel" : "straight", 1e6 * c.overlap);
    SCOPED_TRACE(name);
    RigSpec spec;
    spec.law = c.yielding ? shipped_law() : kStraightLaw;
    spec.facets.radius = kRoller;
    spec.facets.psi0 = 0.5 * kPi;  // a ridge on top at the start
    spec.half_length = 0.03;
    spec.rings = 20;
    spec.origin = Vec3(0, 0, -(kRoller + kStrawRadius - c.overlap));
    spec.joint_axis = Vec3::UnitY();
    spec.revolute = true;
    spec.velocity = kOmega;
    spec.start_time = kSettle;
    spec.mass_scaling = 1000.0;
    spec.segments = 3;
    spec.straw_direction = Vec3::UnitY();
    spec.straw_start = Vec3(0, -0.5 * spec.segments * kSegment - 0.4e-3, 0);
    Rig rig(spec);
    Simulation& sim = rig.sim();
    std::function<double(double, double)> f_v;
    if (c.yielding) {
      const PlasticCurveSet& curves = rig.curves();
      f_v = [&curves](double d, double) { return curves.force(d, 0.0); };
    } else {
      f_v = [](double d, double) { return kStraightKe * d; };
    }
    while (sim.state().time < kSettle) sim.step();
    double f_lo = 1e300, f_hi = -1e300, r_lo = 1e300, r_hi = -1e300, i_lo = 1e300, i_hi = -1e300;
    double worst = 0.0;
    int samples = 0;
    for (int i = 0; rig.joint_position() < turn; ++i) {
      sim.step();
      if (i % 5) continue;
      const double force = -rig.load().z();
      const double ref = -rig.reference(f_v, 2000).z();
      ++samples;
      f_lo = std::min(f_lo, force), f_hi = std::max(f_hi, force);
      i_lo = std::min(i_lo, ref), i_hi = std::max(i_hi, ref);
      r_lo = std::min(r_lo, force / ref), r_hi = std::max(r_hi, force / ref);
      worst = std::max(worst, std::abs(force / ref - 1.0));
    }
    std::printf("[measured] straw along a turning roller, %s: %d samples over %.3f facets: "
                "F %.6g..%.6g N (ripple %.3f %%), integral %.6g..%.6g N (ripple %.3f %%), "
                "F / integral %.5f..%.5f (ripple %.3f %%), worst |F/int - 1| %.3f %%\n",
                name.c_str(), samples, turn / (2.0 * kPi / kSides), f_lo, f_hi,
                100.0 * (f_hi / f_lo - 1.0), i_lo, i_hi, 100.0 * (i_hi / i_lo - 1.0), r_lo, r_hi,
                100.0 * (r_hi / r_lo - 1.0), 100.0 * worst);
    EXPECT_LT(worst, 0.01);
    EXPECT_LT(r_hi / r_lo - 1.0, 0.01);
  }
  std::printf("[measured] turning roller test: %.1f s\n", seconds_since(t_start));
}

}  // namespace
}  // namespace stemsim::test
