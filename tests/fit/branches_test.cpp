// Splitting load–unload–reload records into virgin, unloading and reloading branches.
#include "fit/branches.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stemsim {
namespace {

/// 0 -> a0 -> 0 -> a1 -> 0 ..., unit steps.
std::vector<double> cycles(const std::vector<int>& amplitudes) {
  std::vector<double> x;
  for (const int a : amplitudes) {
    for (int i = 0; i <= a; ++i) x.push_back(i);
    for (int i = a - 1; i >= 0; --i) x.push_back(i);
  }
  return x;
}

TEST(Branches, ThreeCyclesOfGrowingAmplitude) {
  const auto x = cycles({10, 20, 30});
  const auto b = split_branches(x);
  // virgin, unload, reload, virgin, unload, reload, virgin, unload
  ASSERT_EQ(b.size(), 8u);
  const BranchKind expected[] = {BranchKind::Virgin, BranchKind::Unloading, BranchKind::Reloading,
                                 BranchKind::Virgin, BranchKind::Unloading, BranchKind::Reloading,
                                 BranchKind::Virgin, BranchKind::Unloading};
  std::size_t covered = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].kind, expected[i]) << i;
    EXPECT_EQ(b[i].begin, covered) << i;  // contiguous, each point once
    covered = b[i].end;
  }
  EXPECT_EQ(covered, x.size());
  // Unloading from 10, 20, 30; the second virgin stretch starts past 10.
  EXPECT_DOUBLE_EQ(b[1].history_max, 10.0);
  EXPECT_DOUBLE_EQ(x[b[1].peak_index], 10.0);
  EXPECT_DOUBLE_EQ(b[4].history_max, 20.0);
  EXPECT_DOUBLE_EQ(b[7].history_max, 30.0);
  EXPECT_DOUBLE_EQ(x[b[3].begin], 11.0);
  EXPECT_DOUBLE_EQ(x[b[2].end - 1], 10.0);  // reloading up to the earlier maximum
}

TEST(Branches, NoiseBelowHysteresisDoesNotCut) {
  std::vector<double> x;
  for (int i = 0; i <= 100; ++i) x.push_back(i + 0.3 * std::sin(7.0 * i));  // wiggles +-0.3
  const auto b = split_branches(x, 1.0);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].kind, BranchKind::Virgin);
  EXPECT_EQ(b[0].end, x.size());
}

TEST(Branches, PartialUnloadAndReloadBelowMaximum) {
  // 0..10, back to 6, up to 8 (below 10: reloading), back to 0.
  std::vector<double> x;
  for (int i = 0; i <= 10; ++i) x.push_back(i);
  for (int i = 9; i >= 6; --i) x.push_back(i);
  for (int i = 7; i <= 8; ++i) x.push_back(i);
  for (int i = 7; i >= 0; --i) x.push_back(i);
  const auto b = split_branches(x, 0.5);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[2].kind, BranchKind::Reloading);
  EXPECT_EQ(b[3].kind, BranchKind::Unloading);
  EXPECT_DOUBLE_EQ(b[3].history_max, 10.0);  // d_max stays the record, not the last peak
}

}  // namespace
}  // namespace stemsim
