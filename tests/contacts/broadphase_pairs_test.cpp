// Issue 3: the broadphase pair set contains every pair a brute-force AABB test finds on a
// random bed of stems (no pair missing), also after the stems move, both within the Verlet
// skin (no rebuild) and beyond it (rebuild).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <random>
#include <set>
#include <utility>

#include <omp.h>

#include "collision/broadphase.hpp"
#include "sim/model_builder.hpp"
#include "../sim/wheat_fixture.hpp"

namespace stemsim {
namespace {

constexpr int kStems = 420;
constexpr int kSegmentsPerStem = 6;

/// A random bed: kStems short wheat stems placed without overlap, randomly oriented, in a box.
BuiltScenario random_bed() {
  return build_scenario(test::random_fill("broadphase-bed", kStems, kSegmentsPerStem, 0.03, 0.1));
}

using PairSet = std::set<std::pair<int, int>>;

/// All pairs of segments whose capsule AABBs (axis end points grown by the radius, and by
/// `grow` more) overlap, neighbours of one stem excluded. Plain arrays: this also runs under
/// the sanitizers.
PairSet brute_force_pairs(const Model& m, const State& s, double grow = 0.0) {
  const int n = static_cast<int>(m.segments.size());
  std::vector<std::array<double, 6>> box(n);  // m: lo x, y, z, hi x, y, z
  for (int i = 0; i < n; ++i) {
    const Vec3 half = s.orientation[i] * Vec3(m.segments.half_length[i], 0, 0);
    const Vec3 e0 = s.position[i] - half, e1 = s.position[i] + half;
    const double r = m.segments.radius[i] + grow;
    for (int k = 0; k < 3; ++k) {
      box[i][k] = std::min(e0[k], e1[k]) - r;
      box[i][k + 3] = std::max(e0[k], e1[k]) + r;
    }
  }
  PairSet out;
  for (int i = 0; i < n; ++i) {
    const auto& bi = box[i];
    for (int j = i + 1; j < n; ++j) {
      const auto& bj = box[j];
      if (bi[0] > bj[3] || bj[0] > bi[3] || bi[1] > bj[4] || bj[1] > bi[4] || bi[2] > bj[5] ||
          bj[2] > bi[5]) {
        continue;
      }
      if (m.segments.stem[i] == m.segments.stem[j] &&
          std::abs(m.segments.index_in_stem[i] - m.segments.index_in_stem[j]) <= 1) {
        continue;
      }
      out.insert({i, j});
    }
  }
  return out;
}

PairSet listed_pairs(const Broadphase& bp) {
  PairSet out;
  for (const SegmentPair& p : bp.segment_pairs()) out.insert({p.a, p.b});
  return out;
}

/// Pairs of `expected` missing from `listed`.
int missing(const PairSet& expected, const PairSet& listed) {
  int count = 0;
  for (const auto& p : expected) count += listed.count(p) == 0;
  return count;
}

Quat random_rotation(std::mt19937_64& rng, double max_angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 axis = Vec3(n(rng), n(rng), n(rng)).normalized();
  return Quat(Eigen::AngleAxisd(max_angle * u(rng), axis));
}

Vec3 random_in_ball(std::mt19937_64& rng, double radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec3 v;
  do v = Vec3(u(rng), u(rng), u(rng));
  while (v.squaredNorm() > 1.0);
  return radius * v;
}

class BroadphasePairs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { bed_ = new BuiltScenario(random_bed()); }  // built once
  static void TearDownTestSuite() {
    delete bed_;
    bed_ = nullptr;
  }
  void SetUp() override { ASSERT_GE(bed_->model->segments.size(), 2000u); }
  static BuiltScenario* bed_;
  BuiltScenario& built_ = *bed_;
  const double skin_ = 0.5 * 0.5 * test::kDiameter;  // m, as the contact stage: half the smallest radius
};
BuiltScenario* BroadphasePairs::bed_ = nullptr;

TEST_F(BroadphasePairs, ContainsEveryBruteForceAabbPairOnARandomBed) {
  const Model& m = *built_.model;
  Broadphase bp(m, {}, skin_);
  ASSERT_TRUE(bp.update(m, built_.state, {}));
  const PairSet expected = brute_force_pairs(m, built_.state);
  const PairSet listed = listed_pairs(bp);
  EXPECT_GT(expected.size(), 500u) << "the bed must be dense enough to test anything";
  EXPECT_EQ(missing(expected, listed), 0) << "of " << expected.size() << " pairs";
  std::cout << "  " << m.segments.size() << " segments: " << expected.size()
            << " brute-force AABB pairs, " << listed.size() << " listed (skin " << skin_ * 1e3
            << " mm)\n";
  // Listed pairs are sorted, unique, a < b, and never neighbours of one stem.
  const auto& pairs = bp.segment_pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ASSERT_LT(pairs[k].a, pairs[k].b);
    if (k > 0) {
      ASSERT_TRUE(pairs[k - 1].a < pairs[k].a ||
                  (pairs[k - 1].a == pairs[k].a && pairs[k - 1].b < pairs[k].b));
    }
    const bool neighbours =
        m.segments.stem[pairs[k].a] == m.segments.stem[pairs[k].b] &&
        std::abs(m.segments.index_in_stem[pairs[k].a] - m.segments.index_in_stem[pairs[k].b]) <= 1;
    ASSERT_FALSE(neighbours) << pairs[k].a << "-" << pairs[k].b;
  }
  EXPECT_TRUE(bp.link_pairs().empty());
}

TEST_F(BroadphasePairs, MovesWithinTheSkinKeepEveryPairWithoutRebuilding) {
  const Model& m = *built_.model;
  State s = built_.state;
  Broadphase bp(m, {}, skin_);
  ASSERT_TRUE(bp.update(m, s, {}));
  const PairSet before = brute_force_pairs(m, s);
  std::mt19937_64 rng(7);
  int new_pairs = 0;
  for (int round = 0; round < 3; ++round) {
    // Every axis end moves less than skin / 2 from where it was at the rebuild: translation
    // below 0.2 skin plus rotation about the centre below 0.25 skin at the ends.
    State moved = s;
    for (std::size_t i = 0; i < m.segments.size(); ++i) {
      moved.position[i] += random_in_ball(rng, 0.2 * skin_);
      const double angle = 0.25 * skin_ / m.segments.half_length[i];
      moved.orientation[i] = (random_rotation(rng, angle) * moved.orientation[i]).normalized();
    }
    EXPECT_FALSE(bp.update(m, moved, {})) << "round " << round << ": no rebuild expected";
    const PairSet expected = brute_force_pairs(m, moved);
    for (const auto& p : expected) new_pairs += before.count(p) == 0;
    EXPECT_EQ(missing(expected, listed_pairs(bp)), 0) << "round " << round;
  }
  EXPECT_GT(new_pairs, 0) << "the moves must create AABB overlaps that were not there";
  std::cout << "  3 moves within the skin: " << new_pairs << " new AABB pairs, all listed\n";
  EXPECT_EQ(bp.rebuilds(), 1);
}

TEST_F(BroadphasePairs, LargeMovesRebuildAndKeepEveryPair) {
  // Ten rebuilds: the tree is refitted between fresh builds (every 8th rebuild), and either
  // way the list is exactly the pairs whose boxes, grown by skin / 2 each, overlap.
  const Model& m = *built_.model;
  State s = built_.state;
  Broadphase bp(m, {}, skin_);
  ASSERT_TRUE(bp.update(m, s, {}));
  std::mt19937_64 rng(11);
  for (int round = 0; round < 10; ++round) {
    for (std::size_t i = 0; i < m.segments.size(); ++i) {
      s.position[i] += random_in_ball(rng, round < 3 ? 4e-3 : 1e-3);
      s.orientation[i] = (random_rotation(rng, round < 3 ? 1.0 : 0.2) * s.orientation[i]).normalized();
    }
    EXPECT_TRUE(bp.update(m, s, {})) << "round " << round << ": a rebuild is expected";
    // The grown-box pairs contain every plain AABB pair, so equality means none is missing.
    const PairSet expected = brute_force_pairs(m, s, 0.5 * skin_);
    const PairSet listed = listed_pairs(bp);
    EXPECT_EQ(missing(expected, listed), 0)
        << "round " << round << ", " << expected.size() << " pairs";
    EXPECT_EQ(listed.size(), expected.size()) << "round " << round;
  }
  EXPECT_EQ(bp.rebuilds(), 11);
}

TEST_F(BroadphasePairs, LinkPairsAreExactlyTheOverlappingBoxes) {
  // Three link boxes (a slab through the bed, a tilted block at a corner, one without
  // geometry) against the 2,520 segments: the list is every (segment, link) whose boxes,
  // each grown by skin / 2, overlap, sorted, for 1 and 2 threads.
  const Model& m = *built_.model;
  const std::vector<std::pair<Vec3, Vec3>> local = {
      {Vec3(-0.06, -0.06, -0.002), Vec3(0.06, 0.06, 0.002)},
      {Vec3(-0.01, -0.02, -0.01), Vec3(0.01, 0.02, 0.01)},
      {Vec3::Constant(1.0), Vec3::Constant(-1.0)}};
  std::vector<Eigen::Isometry3d> poses(3, Eigen::Isometry3d::Identity());
  poses[0].translation() = Vec3(0.05, 0.05, 0.05);
  poses[1].linear() = Eigen::AngleAxisd(0.6, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  poses[1].translation() = Vec3(0.01, 0.09, 0.02);
  const double g = 0.5 * skin_;
  std::set<std::pair<int, int>> expected;
  for (int l = 0; l < 2; ++l) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1) ? local[l].second.x() : local[l].first.x(),
                        (c & 2) ? local[l].second.y() : local[l].first.y(),
                        (c & 4) ? local[l].second.z() : local[l].first.z());
      lo = lo.cwiseMin(poses[l] * corner);
      hi = hi.cwiseMax(poses[l] * corner);
    }
    lo -= Vec3::Constant(g);
    hi += Vec3::Constant(g);
    for (int i = 0; i < static_cast<int>(m.segments.size()); ++i) {
      const Vec3 half = built_.state.orientation[i] * Vec3(m.segments.half_length[i], 0, 0);
      const Vec3 e0 = built_.state.position[i] - half, e1 = built_.state.position[i] + half;
      const Vec3 r = Vec3::Constant(m.segments.radius[i] + g);
      const Vec3 slo = e0.cwiseMin(e1) - r, shi = e0.cwiseMax(e1) + r;
      if ((slo.array() <= hi.array()).all() && (shi.array() >= lo.array()).all()) expected.insert({i, l});
    }
  }
  ASSERT_GT(expected.size(), 100u);
  const int threads = omp_get_max_threads();
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    Broadphase bp(m, local, skin_);
    ASSERT_TRUE(bp.update(m, built_.state, poses));
    std::set<std::pair<int, int>> listed;
    const auto& pairs = bp.link_pairs();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      listed.insert({pairs[k].segment, pairs[k].link});
      if (k > 0) {
        ASSERT_TRUE(pairs[k - 1].segment < pairs[k].segment ||
                    (pairs[k - 1].segment == pairs[k].segment && pairs[k - 1].link < pairs[k].link));
      }
    }
    EXPECT_EQ(listed.size(), pairs.size()) << "duplicates, " << t << " thread(s)";
    EXPECT_TRUE(listed == expected) << listed.size() << " listed, " << expected.size()
                                    << " expected, " << t << " thread(s)";
  }
  omp_set_num_threads(threads);
}

TEST_F(BroadphasePairs, ListIsTheSameForOneAndTwoThreads) {
  const Model& m = *built_.model;
  const int threads = omp_get_max_threads();
  std::vector<std::vector<std::pair<int, int>>> lists;
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    Broadphase bp(m, {}, skin_);
    bp.update(m, built_.state, {});
    std::vector<std::pair<int, int>> list;
    for (const SegmentPair& p : bp.segment_pairs()) list.emplace_back(p.a, p.b);
    lists.push_back(list);
  }
  omp_set_num_threads(threads);
  EXPECT_GT(lists[0].size(), 500u);
  EXPECT_TRUE(lists[0] == lists[1]) << lists[0].size() << " vs " << lists[1].size() << " pairs";
}

}  // namespace
}  // namespace stemsim
