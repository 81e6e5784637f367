#include "feed/fed_charge.hpp"

#include <random>

namespace stemsim {

namespace {

/// The random stream of charge `index`: the scenario seed and the index through a seed
/// sequence (std::seed_seq is specified exactly, so the stream is the same everywhere).
std::mt19937_64 charge_stream(const Scenario& sc, int index) {
  const std::uint64_t seed = sc.simulation.seed;
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    0xfeedu, static_cast<std::uint32_t>(index)};
  return std::mt19937_64(seq);
}

std::vector<StemProperties> draw_properties(const Scenario& sc, std::mt19937_64& rng) {
  const FeedSpec& feed = *sc.feed;
  std::vector<StemProperties> props(feed.count);
  for (StemProperties& p : props) p = sample_stem(sc.stems[feed.group], rng);
  return props;
}

}  // namespace

FedCharge draw_charge(const Scenario& sc, int index, std::vector<PlacedStem> obstacles) {
  std::mt19937_64 rng = charge_stream(sc, index);
  FedCharge c;
  c.props = draw_properties(sc, rng);
  const StemGroupSpec& group = sc.stems[sc.feed->group];
  for (int k = 0; k < static_cast<int>(c.props.size()); ++k)
    c.poses.push_back(
        place_stem(sc.feed->placement, k, c.props[k], group.curvature_direction, obstacles, rng));
  return c;
}

FedCharge charge_properties(const Scenario& sc, int index) {
  std::mt19937_64 rng = charge_stream(sc, index);
  FedCharge c;
  c.props = draw_properties(sc, rng);
  StemPose corner;
  corner.start = sc.feed->placement.region.lo;
  corner.curvature_direction = sc.stems[sc.feed->group].curvature_direction;
  c.poses.assign(c.props.size(), corner);
  return c;
}

std::vector<PlacedStem> segment_capsules(const Model& model, const State& state) {
  const SegmentParams& seg = model.segments;
  std::vector<PlacedStem> out(seg.size());
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const Vec3 axis = state.orientation[i] * Vec3::UnitX();  // body x along the axis
    const Vec3 a = state.position[i] - seg.half_length[i] * axis;
    const Vec3 b = state.position[i] + seg.half_length[i] * axis;
    const double r = seg.radius[i];
    out[i] = {a, b, r, a.cwiseMin(b) - Vec3::Constant(r), a.cwiseMax(b) + Vec3::Constant(r)};
  }
  return out;
}

}  // namespace stemsim
