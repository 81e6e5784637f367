#pragma once
// The Model: everything that stepping never changes (style.md: model vs state).
// Hot per-segment data are flat arrays indexed by segment id.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

class ContactMatrix;  // compiled material-pair laws (contact/)
struct MachineModel;  // machine links, meshes and motion (sim/machine_model.hpp)

/// Static parameters of all segments (structure of arrays).
struct SegmentParams {
  std::vector<double> mass;          // kg, including mass scaling
  std::vector<Vec3> inertia_body;    // kg m^2, principal, body x along the axis
  std::vector<double> half_length;   // m
  std::vector<double> radius;        // m, outer
  std::vector<double> wall;          // m
  std::vector<int> stem;             // owning stem id; a stem's segments have consecutive ids
  std::vector<int> index_in_stem;    // 0 .. segments-1
  // Free stem ends (capsule end caps that take part in contacts): bit 0 the end at s = 0 of
  // the axis (the stem's first segment), bit 1 the end at s = l (its last).
  std::vector<std::uint8_t> free_ends;
  std::vector<double> end_stiffness; // N/m, the end-contact law's k_end (contact/end_bearing.hpp)
  std::size_t size() const { return mass.size(); }
};

struct StemInfo {
  int first_segment = 0;
  int segment_count = 0;
  int material = 0;       // index into Model::materials
  int group = 0;          // index of the scenario stem group
  double length = 0.0;    // m
  bool starts_damaged = false;
};

/// A joint between two bodies; a body index of -1 is the fixed world with the pose given here.
/// Joints join neighbouring segments of a stem, and supports join a segment to the world.
struct JointParams {
  int a = -1, b = -1;               // segment ids (-1 = world)
  Vec3 a_local = Vec3::Zero();      // attachment point in a's body frame (world frame if a = -1), m
  Vec3 b_local = Vec3::Zero();      // attachment point in b's body frame (world frame if b = -1), m
  Quat world_orientation_a = Quat::Identity();  // pose of the world "body" when a = -1
  Quat world_orientation_b = Quat::Identity();  // pose of the world "body" when b = -1
  Quat rest_rotation = Quat::Identity();        // q_a^-1 q_b at rest (natural shape)
  double k_spring = 0.0;   // N/m, zero-length point spring along the joint axis: k_t = E A / l (physics.md §1)
  double c_spring = 0.0;   // N s/m
  // N/m, N s/m: the point spring across the joint axis (stem joints: k_t / 4, the penalty that
  // holds the segment ends together; README "The model in short"). Supports: k_spring, one
  // spring in every direction.
  double k_shear = 0.0;
  double c_shear = 0.0;
  double k_bend = 0.0;     // N m/rad, k_b = E I / l
  double c_bend = 0.0;     // N m s/rad
  double k_torsion = 0.0;  // N m/rad, k_tor = G J / l
  double c_torsion = 0.0;  // N m s/rad
  bool transmits_moment = true;  // false for a pinned support
  bool slides_along_b_axis = false;  // sliding support: no point force along b's body x axis
  double critical_moment = 0.0;  // N m, bending moment past which the joint buckles (0 = never)
  double buckled_factor = 1.0;   // bending stiffness factor once buckled
  int station_a = -1, station_b = -1;  // plastic-history stations next to the joint (-1 = none)
  double damaged_factor = 1.0;   // bending stiffness factor when a station next to it is damaged
};

struct PointLoad {
  int segment = 0;
  Vec3 local_point = Vec3::Zero();  // body frame, m
  Vec3 force = Vec3::Zero();        // N, world frame, constant
};

struct MaterialInfo {
  MaterialSpec spec;
  double bending_damage_factor = 1.0;  // joint bending stiffness factor at damaged locations
};

/// What bounds an adaptive step besides the contacts of the moment (sim/adaptive_step.hpp).
struct StepBounds {
  std::vector<double> joint_lambda;  // 1/s^2 per segment: Gershgorin sum of its joint springs
  std::vector<double> mobility;      // 1/kg per segment: 1/m + h^2/I, a force at its end
  std::vector<double> touch_lambda;  // 1/s^2 per segment: a contact that begins in one step
  double machine_limit = 0.0;        // s: load-driven joints' own limit (+inf: none)
  double safety_factor = 0.3;        // of the stable limit
};

struct Model {
  std::string name;
  SegmentParams segments;
  std::vector<StemInfo> stems;
  std::vector<JointParams> joints;
  // Joints touching each segment, compressed rows: entries joint_entries[joint_offsets[s] ..
  // joint_offsets[s+1]) hold 2*joint + side (side 0 = the joint's body a, 1 = body b).
  std::vector<int> joint_offsets, joint_entries;
  std::vector<PointLoad> loads;
  std::vector<MaterialInfo> materials;
  std::shared_ptr<const ContactMatrix> contacts;  // null when no contact is possible
  std::shared_ptr<const MachineModel> machine;    // null when there is no machine
  int stations_per_segment = 4;  // plastic-history points per segment

  // Settings
  double time_step = 0.0;          // s
  double time_step_limit = 0.0;    // s, stable limit estimate
  /// Adaptive steps (`time_step: adaptive`): each step from the stiffness in use, within
  /// `step_bounds` (sim/adaptive_step.hpp); time_step is then the first step's ceiling.
  bool adaptive_time_step = false;
  StepBounds step_bounds;
  double duration = 0.0;           // s
  Vec3 gravity = Vec3::Zero();     // m/s^2
  double global_damping = 0.0;     // 1/s
  double mass_scaling = 1.0;
  double output_every = 0.0;       // s
  std::uint64_t seed = 1;

  int station_count() const {
    return static_cast<int>(segments.size()) * stations_per_segment;
  }
};

}  // namespace stemsim
