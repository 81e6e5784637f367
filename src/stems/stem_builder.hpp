#pragma once
// Builds the segments and joints of one stem from its sampled properties (physics.md §1).
#include <random>

#include "core/vec.hpp"
#include "scenario/scenario.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// The point spring of a joint between two segments holds their ends together (no shear
/// deformation: Euler-Bernoulli, physics.md §1) with E A / l along the joint axis and this
/// fraction of it across. Across, the segments turn as well as move, which makes the joint
/// point four times as mobile (1/m + h^2/I = 4/m for a slender segment): at a quarter of the
/// axial stiffness the zig-zag mode of a chain is no faster than its axial one (16 k/4 / m =
/// 4 k / m), so it no longer sets the time step. The shear compliance it leaves is
/// 12 I / (A L^2) of a cantilever's bending deflection (0.56 % for the 50 mm default straw;
/// a real straw's own shear, G = 0.4 GPa, is six times that).
inline constexpr double kJointShearFraction = 0.25;

/// One stem's properties after sampling its group's distributions.
struct StemProperties {
  double length = 0.0;          // m
  double outer_diameter = 0.0;  // m, at the start
  double wall_thickness = 0.0;  // m
  double taper = 1.0;           // end diameter / start diameter
  double curvature = 0.0;       // 1/m, natural curvature
  int segments = 1;
};

/// A stem's properties drawn from its group's distributions (length, D, t, curvature, taper).
StemProperties sample_stem(const StemGroupSpec& group, std::mt19937_64& rng);

/// Where and how the stem lies initially.
struct StemPose {
  Vec3 start = Vec3::Zero();       // m, first end point of the axis
  Vec3 direction = Vec3::UnitX();  // unit, initial direction of the first segment
  Vec3 curvature_direction = Vec3::UnitZ();  // the stem curves towards this side
};

/// Appends the stem's segments (params and initial state) and its internal joints.
/// Returns the stem index.
int append_stem(const StemGroupSpec& group, int group_index, int material_index,
                const MaterialSpec& material, const StemProperties& props, const StemPose& pose,
                Model& model, State& state);

/// Adds a support (clamped or pinned joint to the world) at a fraction of a stem's length.
void append_support(const SupportSpec& support, int stem, const MaterialSpec& material,
                    Model& model, const State& state);

/// Adds a constant point load at a fraction of a stem's length.
void append_point_load(const PointLoadSpec& load, int stem, Model& model);

/// Finds the segment and the body-frame point at a fraction (0..1) of a stem's length.
std::pair<int, Vec3> stem_point_at(const Model& model, int stem, double fraction);

}  // namespace stemsim
