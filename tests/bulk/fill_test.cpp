// A fill has no overlapping stems (exact segment-segment distance of every pair of segments of
// different stems, src/geometry) and the same seed gives the same bed; the shipped bulk-box
// bed is checked, and dense random and planar fills.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/segment_segment.hpp"
#include "repo_paths.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"

namespace stemsim {
namespace {

struct Axis {
  Vec3 a, b;
  double radius;
  int stem;
};

std::vector<Axis> axes(const BuiltScenario& built) {
  const Model& m = *built.model;
  std::vector<Axis> out;
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const Vec3 half = built.state.orientation[i] * Vec3(m.segments.half_length[i], 0, 0);
    out.push_back({built.state.position[i] - half, built.state.position[i] + half,
                   m.segments.radius[i], m.segments.stem[i]});
  }
  return out;
}

BuiltScenario build(const std::vector<std::string>& overrides) {
  return build_scenario(
      read_scenario(test::source_path("machines/bulk-box/bulk-box.yaml"), overrides));
}

/// Smallest gap (m) between the capsule surfaces of segments of different stems.
double smallest_gap(const std::vector<Axis>& s) {
  double gap = INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (s[i].stem == s[j].stem) continue;
      const double d = closest_segment_segment(s[i].a, s[i].b, s[j].a, s[j].b).distance;
      gap = std::min(gap, d - s[i].radius - s[j].radius);
    }
  return gap;
}

TEST(BulkFill, ShippedBedHasNoOverlaps) {
  const BuiltScenario built = build({});
  ASSERT_GE(built.model->stems.size(), 50u);
  EXPECT_GE(smallest_gap(axes(built)), 0.0);
}

TEST(BulkFill, DenseRandomAndPlanarFillsHaveNoOverlaps) {
  for (const std::string orientation : {"random", "planar"}) {
    SCOPED_TRACE(orientation);
    const BuiltScenario built =
        build({"stems.0.placement.orientation=" + orientation, "stems.0.length=0.03",
               "stems.0.count=150"});
    EXPECT_GE(smallest_gap(axes(built)), 0.0);
  }
}

TEST(BulkFill, PlanarFillLiesFlat) {
  const BuiltScenario built = build({});
  for (const Axis& s : axes(built)) EXPECT_NEAR(s.a.z(), s.b.z(), 1e-12);
}

TEST(BulkFill, SameSeedGivesTheSameBed) {
  const std::vector<Axis> first = axes(build({"simulation.seed=7"}));
  const std::vector<Axis> again = axes(build({"simulation.seed=7"}));
  const std::vector<Axis> other = axes(build({"simulation.seed=8"}));
  ASSERT_EQ(first.size(), again.size());
  bool differs = false;
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].a, again[i].a);
    EXPECT_EQ(first[i].b, again[i].b);
    differs = differs || first[i].a != other[i].a;
  }
  EXPECT_TRUE(differs) << "another seed should give another bed";
}

}  // namespace
}  // namespace stemsim
