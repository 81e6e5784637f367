// Simulation snapshots without the command line: a simulation rebuilt from a snapshot steps
// on bit-identically to the one it was taken from, and `--from`'s start keeps the friction
// springs of the stem pairs (not those against machine parts).
#include <gtest/gtest.h>

#include <cstring>

#include "crossed_bed.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "temp_dir.hpp"

namespace {

using namespace stemsim;

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

class Snapshot : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("press.csv", kCrossedBedPressTable);
    const Scenario sc = read_scenario(dir_.write("bed.yaml", crossed_bed_yaml(0.05, 0.0)));
    built_ = build_scenario(sc);
  }
  test::TempDir dir_{"snapshot"};
  BuiltScenario built_;
};

TEST_F(Snapshot, RebuiltSimulationStepsOnBitIdentically) {
  Simulation original(built_.model, built_.state);
  while (original.state().time < 0.02) original.step();  // pressed: history and springs
  Simulation resumed(built_.model, original.snapshot());
  for (int i = 0; i < 100; ++i) {
    original.step();
    resumed.step();
  }
  const State& a = original.state();
  const State& b = resumed.state();
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.angular_momentum, b.angular_momentum));
  EXPECT_TRUE(same_bits(a.force, b.force));
  EXPECT_EQ(std::memcmp(a.d_max.data(), b.d_max.data(), a.d_max.size() * sizeof(double)), 0);
  EXPECT_EQ(a.damaged, b.damaged);
  EXPECT_EQ(std::memcmp(&a.energy, &b.energy, sizeof(EnergyLedger)), 0);
  const ContactHistory ha = original.snapshot().contacts, hb = resumed.snapshot().contacts;
  EXPECT_EQ(ha.spring_keys, hb.spring_keys);
  EXPECT_TRUE(same_bits(ha.springs, hb.springs));
}

TEST_F(Snapshot, FromStartKeepsTheStemPairSpringsOnly) {
  Simulation original(built_.model, built_.state);
  while (original.state().time < 0.02) original.step();
  const SimulationSnapshot s = original.snapshot();
  State start = built_.state;  // the new scenario's time and machine (here: the same one)
  start.position = s.state.position;
  start.orientation = s.state.orientation;
  start.velocity = s.state.velocity;
  start.angular_momentum = s.state.angular_momentum;
  start.angular_velocity = s.state.angular_velocity;
  const Simulation from(built_.model, start, s.contacts);
  const ContactHistory carried = from.snapshot().contacts;
  int stem_springs = 0, link_springs = 0, kept = 0;
  for (std::size_t k = 0; k < s.contacts.spring_keys.size(); ++k) {
    if (s.contacts.springs[k] == Vec3::Zero()) continue;
    (ContactHistory::is_stem_pair(s.contacts.spring_keys[k]) ? stem_springs : link_springs)++;
  }
  ASSERT_GT(stem_springs, 0);
  ASSERT_GT(link_springs, 0);
  for (std::size_t k = 0; k < carried.spring_keys.size(); ++k) {
    if (carried.springs[k] == Vec3::Zero()) continue;
    EXPECT_TRUE(ContactHistory::is_stem_pair(carried.spring_keys[k])) << carried.spring_keys[k];
    ++kept;
  }
  // Every loaded stem pair still touches at the same positions: all are kept.
  EXPECT_EQ(kept, stem_springs);
}

}  // namespace
