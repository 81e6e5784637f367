// sim/contact_evaluation.hpp apply_history: the largest candidate of a station wins (ties to
// the smaller partner), damage when past the crack deformation, in any order and also when
// threads apply disjoint ranges of stations; a support value only where no run reaches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>

#include "contact_stage/contact_evaluation.hpp"

namespace stemsim {
namespace {

State stations_state(int stations) {
  State s;
  s.d_max.assign(stations, 0.0);
  s.damaged.assign(stations, 0);
  s.d_max_partner.assign(stations, -1);
  return s;
}

TEST(HistoryApply, RangesAndOrderGiveTheResultOfOnePass) {
  constexpr int kStations = 300;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> station(0, kStations - 2), partner(0, 3);
  std::uniform_real_distribution<double> d(0.0, 1e-3);
  std::vector<HistoryCandidate> history;
  for (int i = 0; i < 2000; ++i) {
    history.push_back({station(rng), d(rng), 8e-4, static_cast<std::int16_t>(partner(rng))});
  }
  // The last station only sees a tie: partner 1 wins.
  history.push_back({kStations - 1, 5e-4, 8e-4, 3});
  history.push_back({kStations - 1, 5e-4, 8e-4, 1});
  State whole = stations_state(kStations);
  apply_history(history, whole);

  std::vector<HistoryCandidate> shuffled = history;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  State ranges = stations_state(kStations);
  std::vector<std::uint8_t> reached(kStations);
  for (const auto& [first, last] : {std::pair{0, 97}, std::pair{97, 98}, std::pair{98, kStations}})
    apply_history({&shuffled}, ranges, first, last, reached);

  EXPECT_EQ(ranges.d_max, whole.d_max);
  EXPECT_EQ(ranges.d_max_partner, whole.d_max_partner);
  EXPECT_EQ(ranges.damaged, whole.damaged);
  // The one-pass result is the largest candidate per station, damage past 0.8 mm.
  for (int st = 0; st < kStations; ++st) {
    double largest = 0.0;
    for (const HistoryCandidate& h : history)
      if (h.station == st) largest = std::max(largest, h.deformation);
    EXPECT_EQ(whole.d_max[st], largest) << st;
    EXPECT_EQ(whole.damaged[st] != 0, largest > 8e-4) << st;
  }
  EXPECT_EQ(whole.d_max[kStations - 1], 5e-4);
  EXPECT_EQ(whole.d_max_partner[kStations - 1], 1);
}

TEST(HistoryApply, ASupportValueRaisesOnlyAStationNoRunReaches) {
  // Station 0: a run's own value 2e-4 and a larger support value 3e-4 (the linear continuation
  // of a neighbouring run past a joint): the run's value is the location's. Station 1: only a
  // support value: it raises. Station 2: a support value below d_max: nothing. The support
  // value never cracks (its crack deformation is infinite).
  State s = stations_state(3);
  s.d_max[2] = 1e-4;
  const double never = std::numeric_limits<double>::infinity();
  const std::vector<HistoryCandidate> first_list{{0, 3e-4, never, 2, 1}, {1, 5e-5, never, 2, 1}};
  const std::vector<HistoryCandidate> second_list{{0, 2e-4, 8e-4, 2, 0}, {2, 5e-5, never, 2, 1}};
  std::vector<std::uint8_t> reached(3);
  apply_history({&first_list, &second_list}, s, 0, 3, reached);
  EXPECT_EQ(s.d_max[0], 2e-4);
  EXPECT_EQ(s.d_max[1], 5e-5);
  EXPECT_EQ(s.d_max[2], 1e-4);
  EXPECT_EQ(s.damaged[0] + s.damaged[1] + s.damaged[2], 0);
}

}  // namespace
}  // namespace stemsim
