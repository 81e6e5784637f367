// The checkpoint file on its own: every number comes back bit for bit (also -0, NaN payloads,
// subnormals), and a file that is not a whole checkpoint is bad input naming the file.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "checkpoint/checkpoint.hpp"
#include "checkpoint/checkpoint_refusal.hpp"
#include "core/input_error.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace {

using namespace stemsim;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

/// Awkward doubles: -0, a subnormal, a NaN with a payload, the largest, an inexact decimal.
std::vector<double> awkward() {
  return {-0.0, std::numeric_limits<double>::denorm_min(),
          std::bit_cast<double>(0x7ff8000000000123ull), std::numeric_limits<double>::max(),
          0.1 + 0.2, -1.0 / 3.0};
}

Checkpoint sample_checkpoint() {
  Checkpoint c;
  c.header.version = STEMSIM_VERSION;
  c.header.scenario_name = "sample";
  c.header.scenario_hash = "0123456789abcdef";
  c.header.segments = 2;
  c.header.step = 42;
  State& s = c.simulation.state;
  const auto v = awkward();
  s.time = v[4];
  s.step = 42;
  s.position = {Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
  s.orientation = {Quat(v[4], v[5], v[0], v[1]), Quat::Identity()};
  s.velocity = s.angular_momentum = s.angular_velocity = s.force = s.torque = s.position;
  s.d_max = v;
  s.damaged = {0, 1};
  s.d_max_partner = {-1, 3};
  s.joint_buckled = {1};
  s.machine_position = {v[5]};
  s.machine_velocity = {v[1]};
  s.energy.kinetic = v[4];
  s.energy.initial_total = v[5];
  ContactHistory& h = c.simulation.contacts;
  h.built = true;
  h.rebuild_position = s.position;
  h.rebuild_orientation = s.orientation;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vec3(v[4], v[5], v[1]);
  h.rebuild_link_poses = {pose};
  h.spring_keys = {(1ull << 32) | 2u, (1ull << 32) | 0x80000000u};
  h.springs = {Vec3(v[4], v[0], v[1]), Vec3::Zero()};
  h.absorbed_elastic_work = v[5];
  h.plastic_work = v[4];
  c.run.next_record = v[4];
  c.run.next_checkpoint = v[5];
  c.run.checkpoints_written = 3;
  c.run.link_names = {"top_plate"};
  SensorSample sample;
  sample.time = v[4];
  sample.position = {v[5]};
  sample.force = {Vec3(v[1], v[2], v[3])};
  sample.torque = {Vec3(v[0], v[4], v[5])};
  c.run.samples = {sample, sample};
  c.run.vtk_stems = {{v[4], "stems_000000.vtp"}};
  c.run.vtk_links = {{v[4], "links_000000.vtp"}};
  c.run.probe_start = {Vec3(v[5], v[4], v[0])};
  c.run.driver.phase_index = 1;
  c.run.driver.phase_start_time = v[5];
  c.run.driver.extra = {{"settled", true}};
  return c;
}

void expect_same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(a[i][k]), bits(b[i][k])) << i << "," << k;
}

TEST(CheckpointFile, EveryNumberRoundTripsBitExactly) {
  const test::TempDir dir("ckpt");
  const Checkpoint c = sample_checkpoint();
  write_checkpoint(dir / "a.ckpt", c);
  const Checkpoint r = read_checkpoint(dir / "a.ckpt");
  EXPECT_EQ(r.header.scenario_hash, c.header.scenario_hash);
  EXPECT_EQ(r.header.step, 42);
  const State& s = r.simulation.state;
  EXPECT_EQ(bits(s.time), bits(c.simulation.state.time));
  EXPECT_EQ(s.step, 42);
  expect_same_bits(s.position, c.simulation.state.position);
  expect_same_bits(s.torque, c.simulation.state.torque);
  ASSERT_EQ(s.orientation.size(), 2u);
  EXPECT_EQ(bits(s.orientation[0].w()), bits(c.simulation.state.orientation[0].w()));
  EXPECT_EQ(bits(s.orientation[0].x()), bits(c.simulation.state.orientation[0].x()));
  ASSERT_EQ(s.d_max.size(), awkward().size());
  for (std::size_t i = 0; i < s.d_max.size(); ++i) EXPECT_EQ(bits(s.d_max[i]), bits(awkward()[i]));
  EXPECT_EQ(s.damaged, c.simulation.state.damaged);
  EXPECT_EQ(s.d_max_partner, c.simulation.state.d_max_partner);
  EXPECT_EQ(s.joint_buckled, c.simulation.state.joint_buckled);
  EXPECT_EQ(bits(s.machine_position[0]), bits(c.simulation.state.machine_position[0]));
  EXPECT_EQ(bits(s.energy.initial_total), bits(c.simulation.state.energy.initial_total));
  const ContactHistory& h = r.simulation.contacts;
  EXPECT_TRUE(h.built);
  EXPECT_EQ(h.spring_keys, c.simulation.contacts.spring_keys);
  expect_same_bits(h.springs, c.simulation.contacts.springs);
  EXPECT_TRUE(h.rebuild_link_poses[0].matrix() == c.simulation.contacts.rebuild_link_poses[0].matrix());
  EXPECT_EQ(bits(h.absorbed_elastic_work), bits(c.simulation.contacts.absorbed_elastic_work));
  EXPECT_EQ(bits(h.plastic_work), bits(c.simulation.contacts.plastic_work));
  EXPECT_EQ(bits(r.run.next_record), bits(c.run.next_record));
  EXPECT_EQ(bits(r.run.next_checkpoint), bits(c.run.next_checkpoint));
  EXPECT_EQ(r.run.checkpoints_written, 3);
  ASSERT_EQ(r.run.samples.size(), 2u);
  EXPECT_EQ(bits(r.run.samples[1].position[0]), bits(c.run.samples[1].position[0]));
  expect_same_bits(r.run.samples[1].force, c.run.samples[1].force);
  EXPECT_EQ(r.run.vtk_stems, c.run.vtk_stems);
  expect_same_bits(r.run.probe_start, c.run.probe_start);
  EXPECT_EQ(r.run.driver.version, RunDriverState::kVersion);
  EXPECT_EQ(r.run.driver.phase_index, 1);
  EXPECT_EQ(bits(r.run.driver.phase_start_time), bits(c.run.driver.phase_start_time));
  EXPECT_EQ(r.run.driver.extra, c.run.driver.extra);
}

TEST(CheckpointFile, TruncatedCorruptOrForeignFilesAreBadInputNamingTheFile) {
  const test::TempDir dir("ckpt");
  write_checkpoint(dir / "a.ckpt", sample_checkpoint());
  const std::string whole = test::read_text(dir / "a.ckpt");
  const auto expect_refused = [&](const std::string& name, const std::string& bytes,
                                  const std::string& reason) {
    test::write_text(dir / name, bytes);
    try {
      read_checkpoint(dir / name);
      ADD_FAILURE() << name << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  expect_refused("cut.ckpt", whole.substr(0, whole.size() - 100), "corrupt or truncated");
  std::string flipped = whole;
  flipped[flipped.size() - 200] ^= 0x10;
  expect_refused("flipped.ckpt", flipped, "does not match");
  expect_refused("foreign.ckpt", "name: not a checkpoint\n", "not a stemsim checkpoint");
  EXPECT_THROW(read_checkpoint(dir / "missing.ckpt"), InputError);
}

TEST(CheckpointRefusal, NamesTheVersionTheScenarioOrTheModelThatDiffers) {
  CheckpointHeader saved = sample_checkpoint().header;
  saved.stems_hash = "aaaa";
  CheckpointHeader now = saved;
  EXPECT_EQ(resume_refusal(saved, now), "");
  EXPECT_EQ(from_refusal(saved, now), "");
  saved.version = "0.0.1";
  EXPECT_NE(resume_refusal(saved, now).find("written by stemsim 0.0.1"), std::string::npos);
  EXPECT_NE(from_refusal(saved, now).find("written by stemsim 0.0.1"), std::string::npos);
  saved.version = now.version;
  now.scenario_hash = "fedcba9876543210";
  EXPECT_NE(resume_refusal(saved, now).find("content hash"), std::string::npos);
  EXPECT_EQ(from_refusal(saved, now), "");  // another scenario is what --from is for
  now.segments = 3;
  EXPECT_NE(resume_refusal(saved, now).find("2 segments, this one 3"), std::string::npos);
  now.segments = saved.segments;
  now.scenario_hash = saved.scenario_hash;
  now.machine_hash = "cccc";
  EXPECT_NE(resume_refusal(saved, now).find("mesh file"), std::string::npos);
  EXPECT_EQ(from_refusal(saved, now), "");  // --from: another machine is the point
  now.stems_hash = "bbbb";
  EXPECT_NE(from_refusal(saved, now).find("stems"), std::string::npos);
}

}  // namespace
