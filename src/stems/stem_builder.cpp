#include "stems/stem_builder.hpp"

#include <algorithm>
#include <cmath>

#include "stems/history_nodes.hpp"
#include "stems/tube_section.hpp"

namespace stemsim {

namespace {

double shear_modulus_of(const MaterialSpec& m) {
  // Isotropic fallback G = E / (2 (1 + nu)) with nu = 0.3 when no shear modulus is given.
  return m.shear_modulus > 0.0 ? m.shear_modulus : m.youngs_modulus / 2.6;
}

/// Damping coefficient 2 zeta sqrt(k m_eff) of a spring-damper.
double damper(double ratio, double stiffness, double effective_mass) {
  return 2.0 * ratio * std::sqrt(stiffness * effective_mass);
}

Vec3 perpendicular_to(const Vec3& d) {
  const Vec3 trial = std::abs(d.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  return (trial - trial.dot(d) * d).normalized();
}

/// Fills the spring-damper constants of a joint whose beam piece has section `sec` and
/// length `beam_length` (k_t = E A / l, k_b = E I / l, k_tor = G J / l, physics.md §1), its
/// point spring `shear_fraction` times as stiff across the axis as along it.
void set_beam_springs(JointParams& j, const TubeSection& sec, double beam_length,
                      const MaterialSpec& m, double mass_eff, const Vec3& inertia_eff,
                      double shear_fraction) {
  j.k_spring = m.youngs_modulus * sec.area() / beam_length;
  j.k_shear = shear_fraction * j.k_spring;
  j.k_bend = m.youngs_modulus * sec.second_moment() / beam_length;
  j.k_torsion = shear_modulus_of(m) * sec.polar_moment() / beam_length;
  const double zeta = m.joint_damping_ratio;
  j.c_spring = damper(zeta, j.k_spring, mass_eff);
  j.c_shear = damper(zeta, j.k_shear, mass_eff);
  j.c_bend = damper(zeta, j.k_bend, inertia_eff.y());
  j.c_torsion = damper(zeta, j.k_torsion, inertia_eff.x());
  j.critical_moment = m.critical_moment;
  j.buckled_factor = m.buckled_bending_factor;
}

double bending_damage_factor(const MaterialSpec& m) {
  double factor = 1.0;
  for (const auto& [partner, c] : m.contact) {
    if (c.has_damage) factor = std::min(factor, c.bending_factor);
  }
  return factor;
}

void resize_state(const Model& model, State& state) {
  const std::size_t n = model.segments.size();
  state.position.resize(n);
  state.orientation.resize(n);
  state.velocity.resize(n, Vec3::Zero());
  state.angular_momentum.resize(n, Vec3::Zero());
  state.angular_velocity.resize(n, Vec3::Zero());
  state.force.resize(n, Vec3::Zero());
  state.torque.resize(n, Vec3::Zero());
  state.d_max.resize(n * model.stations_per_segment, kUntouched);
  state.damaged.resize(n * model.stations_per_segment, 0);
  state.d_max_partner.resize(n * model.stations_per_segment, -1);
}

}  // namespace

StemProperties sample_stem(const StemGroupSpec& g, std::mt19937_64& rng) {
  StemProperties p;
  p.length = g.length.sample(rng);
  p.outer_diameter = g.outer_diameter.sample(rng);
  p.wall_thickness = g.wall_thickness.sample(rng);
  p.curvature = g.curvature.sample(rng);
  p.taper = g.taper.sample(rng);
  p.segments = g.segments;
  return p;
}

int append_stem(const StemGroupSpec& group, int group_index, int material_index,
                const MaterialSpec& material, const StemProperties& props, const StemPose& pose,
                Model& model, State& state) {
  const int n = props.segments;
  const double l = props.length / n;  // m, segment length
  StemInfo info;
  info.first_segment = static_cast<int>(model.segments.size());
  info.segment_count = n;
  info.material = material_index;
  info.group = group_index;
  info.length = props.length;
  info.starts_damaged = group.damaged;
  const int stem_id = static_cast<int>(model.stems.size());
  model.stems.push_back(info);

  // Natural shape: each joint's rest rotation turns the stem by curvature * l about the
  // body axis perpendicular to the stem and to the curvature direction.
  const Vec3 dir = pose.direction.normalized();
  const Quat q0 = Quat::FromTwoVectors(Vec3::UnitX(), dir);
  Vec3 bend_axis_world = dir.cross(pose.curvature_direction);
  if (bend_axis_world.norm() < 1e-9) bend_axis_world = perpendicular_to(dir);
  const Vec3 bend_axis_body = q0.conjugate() * bend_axis_world.normalized();
  const Quat rest(Eigen::AngleAxisd(props.curvature * l, bend_axis_body));

  Quat q = q0;
  Vec3 joint_point = pose.start;
  for (int i = 0; i < n; ++i) {
    // Taper: the diameter changes linearly from start to end (value at the segment centre).
    const double diameter =
        props.outer_diameter * (1.0 + (props.taper - 1.0) * (i + 0.5) / n);
    TubeSection sec{0.5 * diameter, std::min(props.wall_thickness, 0.5 * diameter)};
    const double mass = segment_mass(sec, material.wall_density, l) * model.mass_scaling;
    model.segments.mass.push_back(mass);
    model.segments.inertia_body.push_back(hollow_cylinder_inertia(sec, mass, l));
    model.segments.half_length.push_back(0.5 * l);
    model.segments.radius.push_back(sec.outer_radius);
    model.segments.wall.push_back(sec.wall);
    model.segments.stem.push_back(stem_id);
    model.segments.index_in_stem.push_back(i);
    model.segments.free_ends.push_back(
        static_cast<std::uint8_t>((i == 0 ? 1 : 0) | (i == n - 1 ? 2 : 0)));
    model.segments.end_stiffness.push_back(
        sec.end_bearing_stiffness(material.youngs_modulus));
    const Vec3 axis = q * Vec3::UnitX();
    state.position.push_back(joint_point + 0.5 * l * axis);
    state.orientation.push_back(q);
    joint_point += l * axis;
    q = (q * rest).normalized();
  }
  const std::size_t total = model.segments.size();
  state.velocity.resize(total, Vec3::Zero());
  state.angular_momentum.resize(total, Vec3::Zero());
  state.angular_velocity.resize(total, Vec3::Zero());
  for (int i = 0; i < n; ++i) {
    const int s = info.first_segment + i;
    // Rigid-body initial motion of the whole stem about its start point.
    state.velocity[s] = group.initial_velocity +
                        group.initial_angular_velocity.cross(state.position[s] - pose.start);
    state.angular_velocity[s] = group.initial_angular_velocity;
  }
  resize_state(model, state);
  if (group.damaged) {
    const int k = model.stations_per_segment;
    std::fill(state.damaged.begin() + info.first_segment * k,
              state.damaged.begin() + (info.first_segment + n) * k, 1);
  }

  const double damage_factor = bending_damage_factor(material);
  for (int i = 0; i + 1 < n; ++i) {
    const int a = info.first_segment + i, b = a + 1;
    JointParams j;
    j.a = a;
    j.b = b;
    j.a_local = Vec3(model.segments.half_length[a], 0, 0);
    j.b_local = Vec3(-model.segments.half_length[b], 0, 0);
    j.rest_rotation = rest;
    // The beam piece between two segment centres: length l, the thinner of the two sections.
    const TubeSection sec{std::min(model.segments.radius[a], model.segments.radius[b]),
                          std::min(model.segments.wall[a], model.segments.wall[b])};
    set_beam_springs(j, sec, l, material, 0.5 * model.segments.mass[a],
                     0.5 * model.segments.inertia_body[a], kJointShearFraction);
    j.station_a = (a + 1) * model.stations_per_segment - 1;
    j.station_b = b * model.stations_per_segment;
    j.damaged_factor = damage_factor;
    model.joints.push_back(j);
  }
  return stem_id;
}

std::pair<int, Vec3> stem_point_at(const Model& model, int stem, double fraction) {
  const StemInfo& info = model.stems[stem];
  const double l = info.length / info.segment_count;
  const double s = std::clamp(fraction, 0.0, 1.0) * info.length;
  const int k = std::min(static_cast<int>(s / l), info.segment_count - 1);
  const double x = std::clamp(s - (k + 0.5) * l, -0.5 * l, 0.5 * l);
  return {info.first_segment + k, Vec3(x, 0, 0)};
}

void append_support(const SupportSpec& support, int stem, const MaterialSpec& material,
                    Model& model, const State& state) {
  const auto [segment, local] = stem_point_at(model, stem, support.at);
  const double l = 2.0 * model.segments.half_length[segment];
  JointParams j;
  j.a = -1;
  j.world_orientation_a = state.orientation[segment];
  j.a_local = state.position[segment] + state.orientation[segment] * local;
  j.b = segment;
  j.b_local = local;
  // The beam piece from the support to the segment centre is half a segment long.
  const TubeSection sec{model.segments.radius[segment], model.segments.wall[segment]};
  set_beam_springs(j, sec, 0.5 * l, material, model.segments.mass[segment],
                   model.segments.inertia_body[segment], 1.0);
  j.transmits_moment = support.type == SupportSpec::Type::Clamped;
  j.slides_along_b_axis = support.type == SupportSpec::Type::Sliding;
  j.critical_moment = 0.0;
  model.joints.push_back(j);
}

void append_point_load(const PointLoadSpec& load, int stem, Model& model) {
  const auto [segment, local] = stem_point_at(model, stem, load.at);
  model.loads.push_back(PointLoad{segment, local, load.force});
}

}  // namespace stemsim
