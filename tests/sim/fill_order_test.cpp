// A random fill (sim/stem_placement.hpp) places its stems inside the region without overlaps,
// and numbers them along a Morton curve: stems close in space get close numbers, so contact
// partners' data lies close in memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <numeric>
#include <random>
#include <set>

#include "geometry/segment_segment.hpp"
#include "sim/model_builder.hpp"
#include "stems/stem_placement.hpp"
#include "wheat_fixture.hpp"

namespace stemsim {
namespace {

TEST(MortonOrder, EveryAlignedOctantOfAGridIsOneRunOfTheOrder) {
  // 8 x 8 x 8 cell centres in the unit box, listed in a shuffled order.
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) points.emplace_back((i + 0.5) / 8, (j + 0.5) / 8, (k + 0.5) / 8);
  std::mt19937_64 rng(3);
  std::shuffle(points.begin(), points.end(), rng);
  const std::vector<int> order = morton_order(points, Box{Vec3::Zero(), Vec3::Ones()});

  ASSERT_EQ(order.size(), points.size());
  EXPECT_EQ(std::set<int>(order.begin(), order.end()).size(), points.size());  // a permutation
  // Blocks of 2^(3 level) points of the order fill one aligned cube of side 2^level cells.
  for (int level = 1; level <= 3; ++level) {
    const int run = 1 << (3 * level), side = 1 << level;
    for (std::size_t first = 0; first < order.size(); first += run) {
      std::set<std::array<int, 3>> cubes;
      for (std::size_t r = first; r < first + run; ++r) {
        const Vec3& p = points[order[r]];
        cubes.insert({static_cast<int>(p.x() * 8) / side, static_cast<int>(p.y() * 8) / side,
                      static_cast<int>(p.z() * 8) / side});
      }
      EXPECT_EQ(cubes.size(), 1u) << "level " << level << ", run from " << first;
    }
  }
}

BuiltScenario fill_of(int stems) {
  return build_scenario(test::random_fill("fill-order", stems, 4, 0.03, 0.15));
}

TEST(FillOrder, ConsecutiveStemsOfAFillAreNeighboursInSpace) {
  const BuiltScenario b = fill_of(400);
  const Model& m = *b.model;
  ASSERT_EQ(m.stems.size(), 400u);
  // Stem centres: the mean of its segment centres.
  std::vector<Vec3> centre(m.stems.size(), Vec3::Zero());
  std::vector<int> count(m.stems.size(), 0);
  for (std::size_t s = 0; s < m.segments.size(); ++s) {
    centre[m.segments.stem[s]] += b.state.position[s];
    ++count[m.segments.stem[s]];
  }
  for (std::size_t i = 0; i < centre.size(); ++i) centre[i] /= count[i];
  double consecutive = 0.0, all_pairs = 0.0;
  long pairs = 0;
  for (std::size_t i = 0; i + 1 < centre.size(); ++i) consecutive += (centre[i + 1] - centre[i]).norm();
  consecutive /= static_cast<double>(centre.size() - 1);
  for (std::size_t i = 0; i < centre.size(); ++i)
    for (std::size_t j = i + 1; j < centre.size(); ++j, ++pairs) all_pairs += (centre[j] - centre[i]).norm();
  all_pairs /= static_cast<double>(pairs);
  // Random numbering would give consecutive ~ all_pairs (~0.5 of the box side); along a
  // Morton curve 400 points in a cube are ~ side / 400^(1/3) apart, with a few long jumps.
  std::cout << "consecutive " << consecutive << " m, all pairs " << all_pairs << " m\n";
  EXPECT_LT(consecutive, 0.35 * all_pairs) << consecutive << " m vs " << all_pairs << " m";
}

TEST(FillPlacement, StemsLieInsideTheRegionAndOverlapNoOtherStem) {
  // 450 stems of 30 mm in a 0.1 m cube (~14 % of it inside their capsules): most random
  // tries are refused.
  const BuiltScenario b = build_scenario(test::random_fill("fill-overlap", 450, 3, 0.03, 0.1));
  const Model& m = *b.model;
  ASSERT_EQ(m.stems.size(), 450u);
  const auto n = m.segments.size();
  std::vector<Vec3> e0(n), e1(n);
  for (std::size_t s = 0; s < n; ++s) {
    const Vec3 half = b.state.orientation[s] * Vec3(m.segments.half_length[s], 0, 0);
    e0[s] = b.state.position[s] - half;
    e1[s] = b.state.position[s] + half;
    const double r = m.segments.radius[s];
    for (const Vec3& e : {e0[s], e1[s]}) {
      EXPECT_TRUE((e.array() >= r - 1e-12).all() && (e.array() <= 0.1 - r + 1e-12).all())
          << "segment " << s << " leaves the region";
    }
  }
  long pairs = 0, closest_pairs = 0;
  double closest = 1e300;  // m, smallest gap between segments of different stems
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (m.segments.stem[i] == m.segments.stem[j]) continue;
      ++pairs;
      const double gap = closest_segment_segment(e0[i], e1[i], e0[j], e1[j]).distance -
                         m.segments.radius[i] - m.segments.radius[j];
      if (gap < 1e-3) ++closest_pairs;
      closest = std::min(closest, gap);
    }
  EXPECT_GE(closest, -1e-12) << "two stems of the fill overlap";
  // The fill is dense: many stems were placed less than a millimetre apart.
  EXPECT_GT(closest_pairs, 100) << closest_pairs << " of " << pairs;
}

}  // namespace
}  // namespace stemsim
