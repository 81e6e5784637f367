#pragma once
// Where the stems of a group start: a line of stems, or a random fill of a box without
// initial overlaps (physics.md §6).
#include <random>
#include <vector>

#include "scenario/scenario.hpp"
#include "sim/stem_builder.hpp"

namespace stemsim {

/// A stem already placed, as its straight chord and bounding radius, for overlap checks.
struct PlacedStem {
  Vec3 a, b;      // m, chord end points
  double radius;  // m, capsule radius covering the stem
};

/// Pose of the `index`-th stem of a group. For Fill placement, draws random poses until the
/// stem fits inside the region and overlaps no earlier stem; throws InputError naming the
/// group's placement key when the region is too full.
StemPose place_stem(const PlacementSpec& placement, int index, const StemProperties& props,
                    const Vec3& curvature_direction, std::vector<PlacedStem>& placed,
                    std::mt19937_64& rng);

}  // namespace stemsim
