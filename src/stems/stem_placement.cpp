#include "stems/stem_placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <numbers>

#include "core/input_error.hpp"
#include "geometry/segment_segment.hpp"

namespace stemsim {

namespace {

Vec3 random_unit_vector(std::mt19937_64& rng) {
  // Uniform on the sphere: z uniform in [-1, 1], azimuth uniform.
  std::uniform_real_distribution<double> u(-1.0, 1.0), phi(0.0, 2.0 * std::numbers::pi);
  const double z = u(rng), a = phi(rng);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(a), r * std::sin(a), z};
}

/// Uniform direction perpendicular to the unit `normal`.
Vec3 random_in_plane(const Vec3& normal, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> phi(0.0, 2.0 * std::numbers::pi);
  const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
  const double a = phi(rng);
  return std::cos(a) * u + std::sin(a) * v;
}

/// Chord and bounding radius of a stem of natural curvature kappa: the arc's sagitta.
PlacedStem bounding_capsule(const StemPose& pose, const StemProperties& p) {
  const double chord_angle = p.curvature * p.length;  // rad, total turn
  const double sagitta =
      std::abs(p.curvature) > 0.0
          ? (1.0 - std::cos(0.5 * std::min(std::abs(chord_angle), std::numbers::pi))) /
                std::abs(p.curvature)
          : 0.0;
  const double radius = 0.5 * p.outer_diameter * std::max(1.0, p.taper) + sagitta;
  const Vec3 a = pose.start, b = pose.start + p.length * pose.direction.normalized();
  return {a, b, radius, a.cwiseMin(b) - Vec3::Constant(radius), a.cwiseMax(b) + Vec3::Constant(radius)};
}

/// Capsules closer than the sum of their radii have overlapping bounding boxes, so the exact
/// distance is needed only for those (the same decisions, ~10x faster on a full region).
bool capsules_overlap(const PlacedStem& x, const PlacedStem& y) {
  if ((x.lo.array() > y.hi.array()).any() || (y.lo.array() > x.hi.array()).any()) return false;
  return closest_segment_segment(x.a, x.b, y.a, y.b).distance < x.radius + y.radius;
}

/// The bits of a 21-bit coordinate spread to every third bit of a 63-bit key.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<int> morton_order(const std::vector<Vec3>& points, const Box& region) {
  constexpr double kCells = (1 << 21) - 1;
  const Vec3 extent = (region.hi - region.lo).cwiseMax(Vec3::Constant(1e-300));
  std::vector<std::uint64_t> key(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 u = ((points[i] - region.lo).cwiseQuotient(extent)).cwiseMax(0.0).cwiseMin(1.0);
    key[i] = spread_bits(static_cast<std::uint64_t>(u.x() * kCells)) |
             spread_bits(static_cast<std::uint64_t>(u.y() * kCells)) << 1 |
             spread_bits(static_cast<std::uint64_t>(u.z() * kCells)) << 2;
  }
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return key[x] < key[y]; });
  return order;
}

StemPose place_stem(const PlacementSpec& placement, int index, const StemProperties& props,
                    const Vec3& curvature_direction, std::vector<PlacedStem>& placed,
                    std::mt19937_64& rng) {
  StemPose pose;
  pose.curvature_direction = curvature_direction;
  if (placement.type == PlacementSpec::Type::Line) {
    pose.start = placement.start + index * placement.spacing * placement.offset_direction;
    pose.direction = placement.direction.normalized();
    placed.push_back(bounding_capsule(pose, props));
    return pose;
  }
  const Box& box = placement.region;
  constexpr int kMaxAttempts = 20000;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    if (placement.random_orientation) {
      pose.direction = random_unit_vector(rng);
    } else if (placement.planar_orientation) {
      pose.direction = random_in_plane(placement.direction.normalized(), rng);
    } else {
      pose.direction = placement.direction.normalized();
    }
    PlacedStem trial = bounding_capsule(pose, props);
    // Choose the stem centre so the whole capsule lies inside the box.
    const Vec3 half = 0.5 * props.length * pose.direction.cwiseAbs() +
                      Vec3::Constant(trial.radius);
    const Vec3 lo = box.lo + half, hi = box.hi - half;
    if ((hi - lo).minCoeff() < 0.0) continue;
    const Vec3 centre(lo.x() + unit(rng) * (hi.x() - lo.x()), lo.y() + unit(rng) * (hi.y() - lo.y()),
                      lo.z() + unit(rng) * (hi.z() - lo.z()));
    pose.start = centre - 0.5 * props.length * pose.direction;
    trial = bounding_capsule(pose, props);
    if (std::any_of(placed.begin(), placed.end(),
                    [&](const PlacedStem& other) { return capsules_overlap(trial, other); }))
      continue;
    placed.push_back(trial);
    return pose;
  }
  throw InputError(placement.source.file, placement.source.line, placement.source.key,
                   "a fill region large enough for the stems without overlap",
                   "no free place for stem " + std::to_string(index + 1) + " after " +
                       std::to_string(kMaxAttempts) + " attempts");
}

}  // namespace stemsim
