#pragma once
// Where the stems of a group start: a line of stems, or a random fill of a box without
// initial overlaps (physics.md §6).
#include <random>
#include <vector>

#include "scenario/scenario.hpp"
#include "stems/stem_builder.hpp"

namespace stemsim {

/// A stem already placed, as its straight chord and bounding radius, for overlap checks.
struct PlacedStem {
  Vec3 a, b;      // m, chord end points
  double radius;  // m, capsule radius covering the stem
  Vec3 lo, hi;    // m, the capsule's axis-aligned bounding box
};

/// Pose of the `index`-th stem of a group. For Fill placement, draws random poses until the
/// stem fits inside the region and overlaps no earlier stem; throws InputError naming the
/// group's placement key when the region is too full.
StemPose place_stem(const PlacementSpec& placement, int index, const StemProperties& props,
                    const Vec3& curvature_direction, std::vector<PlacedStem>& placed,
                    std::mt19937_64& rng);

/// The order of `points` along a Morton (Z-order) curve through the box `region`: points
/// close in space come close in the order. A fill group's stems are numbered in this order of
/// their centres, so that stems touching each other also lie close in memory (their contact
/// partners' data is then mostly in cache).
std::vector<int> morton_order(const std::vector<Vec3>& points, const Box& region);

}  // namespace stemsim
