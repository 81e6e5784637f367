// Checkpoint and restart from the command line (README "Checkpoints and restart"): a run
// resumed from a mid-run checkpoint writes the same sensors.csv, stems.csv and summary.json
// (but for wall times) as the run that was never interrupted, on 1 and 2 threads; a
// checkpoint that does not fit is refused with exit 2; a killed run keeps whole outputs; a
// SIGTERM ends the run with everything written and a checkpoint to resume from.
//
// The scenario (crossed_bed.hpp): two crossed layers of six straws on the plate press, pressed,
// partly released and pressed again, with friction against the plates and between the straws:
// by the first checkpoint (t = 0.02 s) the crossings have plastic history and the friction
// springs hold force.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "checkpoint/checkpoint.hpp"
#include "crossed_bed.hpp"
#include "cli_runner.hpp"
#include "repo_paths.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace {

namespace fs = std::filesystem;
using stemsim::test::read_text;
using stemsim::test::run_stemsim_args;

/// summary.json without what depends on the wall clock.
nlohmann::json without_wall_time(nlohmann::json j) {
  for (const char* key : {"wall_time", "stage_time", "segment_steps_per_second"}) j.erase(key);
  return j;
}

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(read_text(out / "summary.json")); }

fs::path checkpoint_file(const fs::path& out, int n) {
  char name[32];
  std::snprintf(name, sizeof name, "checkpoint-%06d.ckpt", n);
  return out / "checkpoints" / name;
}

/// Every line of `text` ends in '\n' and has as many fields as the header.
void expect_whole_csv_lines(const std::string& text) {
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << "row " << rows << ": " << line;
    ++rows;
  }
  EXPECT_GT(rows, 0);
}

/// The .pvd is a whole XML document and names only frames that exist.
void expect_valid_pvd(const fs::path& pvd) {
  const std::string text = read_text(pvd);
  ASSERT_NE(text.find("</VTKFile>"), std::string::npos) << text;
  std::size_t at = 0, frames = 0;
  while ((at = text.find("file=\"", at)) != std::string::npos) {
    at += 6;
    const std::string name = text.substr(at, text.find('"', at) - at);
    EXPECT_TRUE(fs::exists(pvd.parent_path() / name)) << name;
    ++frames;
  }
  EXPECT_GT(frames, 0u);
}

class Restart : public ::testing::Test {
 protected:
  fs::path scenario(double duration = 0.05, double checkpoint_every = 0.02) {
    dir_.write("press.csv", kCrossedBedPressTable);
    return dir_.write("bed.yaml", crossed_bed_yaml(duration, checkpoint_every));
  }
  stemsim::test::CliResult run(const fs::path& sc, const fs::path& out, int threads,
                               std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"run", sc.string(), "--quiet", "--threads",
                                     std::to_string(threads), "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_stemsim_args(args);
  }
  /// Starts `stemsim run` in the background; returns its process id.
  pid_t spawn(const fs::path& sc, const fs::path& out) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string bin = stemsim::test::stemsim_binary();
      const fs::path log = out.string() + ".log";
      std::freopen(log.c_str(), "w", stdout);
      std::freopen(log.c_str(), "a", stderr);
      ::execl(bin.c_str(), bin.c_str(), "run", sc.c_str(), "--quiet", "--threads", "1", "--out",
              out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  }
  /// Waits (polling; no timing is asserted) until `file` exists or the process ended; gives up
  /// after 10 minutes, far beyond any run here. Polled every millisecond so that a caller who
  /// kills the run as soon as the file appears hits it right after it was written (where a
  /// run that writes another output after `file` would still be missing it).
  static bool wait_for(const fs::path& file, pid_t pid) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
    while (std::chrono::steady_clock::now() < deadline) {
      if (fs::exists(file)) return true;
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }
  static int wait_exit(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  stemsim::test::TempDir dir_{"restart"};
};

class ResumeOnThreads : public Restart, public ::testing::WithParamInterface<int> {};

TEST_P(ResumeOnThreads, MidRunCheckpointContinuesBitIdentically) {
  const int threads = GetParam();
  const fs::path sc = scenario();
  const fs::path full = dir_ / "full", resumed = dir_ / "resumed";
  const auto a = run(sc, full, threads);
  ASSERT_EQ(a.exit_code, 0) << a.output << a.err;
  // Checkpoints at 0.02 and 0.04 s and one at the end.
  ASSERT_TRUE(fs::exists(checkpoint_file(full, 3)));

  // The checkpoint holds the state that makes a restart hard: plastic history beyond the
  // elastic limit (6e-5 m), friction springs under load, a pair list.
  const stemsim::Checkpoint c = stemsim::read_checkpoint(checkpoint_file(full, 1));
  EXPECT_GT(*std::max_element(c.simulation.state.d_max.begin(), c.simulation.state.d_max.end()), 6e-5);
  const auto& springs = c.simulation.contacts.springs;
  ASSERT_FALSE(springs.empty());
  const auto loaded = std::count_if(springs.begin(), springs.end(),
                                    [](const stemsim::Vec3& f) { return f.norm() > 0.0; });
  EXPECT_GT(loaded, 0);
  const auto stem_pairs = std::count_if(
      c.simulation.contacts.spring_keys.begin(), c.simulation.contacts.spring_keys.end(),
      [&](std::uint64_t key) { return stemsim::ContactHistory::is_stem_pair(key); });
  EXPECT_GT(stem_pairs, 0);

  const auto b = run(sc, resumed, threads, {"--resume", checkpoint_file(full, 1).string()});
  ASSERT_EQ(b.exit_code, 0) << b.output << b.err;
  const std::string sensors = read_text(full / "sensors.csv");
  ASSERT_GT(std::count(sensors.begin(), sensors.end(), '\n'), 90);
  EXPECT_EQ(sensors, read_text(resumed / "sensors.csv"));
  EXPECT_EQ(read_text(full / "stems.csv"), read_text(resumed / "stems.csv"));
  EXPECT_EQ(without_wall_time(summary_of(full)), without_wall_time(summary_of(resumed)));
  EXPECT_EQ(summary_of(resumed)["complete"], true);
  // The resumed run's VTK series lists every frame, the ones before the checkpoint included.
  // (copied from the checkpoint's run folder where they were written).
  EXPECT_EQ(read_text(full / "vtk" / "stems.pvd"), read_text(resumed / "vtk" / "stems.pvd"));
  expect_valid_pvd(resumed / "vtk" / "stems.pvd");
  expect_valid_pvd(resumed / "vtk" / "links.pvd");
  // Its own checkpoints go on numbering after the one it started from.
  EXPECT_TRUE(fs::exists(checkpoint_file(resumed, 2)));
  EXPECT_FALSE(fs::exists(checkpoint_file(resumed, 1)));
}

INSTANTIATE_TEST_SUITE_P(Threads, ResumeOnThreads, ::testing::Values(1, 2));

TEST_F(Restart, CheckpointOfAChangedScenarioOrModelIsRefusedWithExit2) {
  const fs::path sc = scenario(0.021, 0.02);
  const fs::path full = dir_ / "full";
  ASSERT_EQ(run(sc, full, 1).exit_code, 0);
  const std::string ckpt = checkpoint_file(full, 1).string();
  // A changed value (a --set here; an edited file is the same) is another scenario.
  const auto changed = run(sc, dir_ / "changed", 1,
                           {"--resume", ckpt, "--set", "materials.wheat.friction.wheat=0.3"});
  EXPECT_EQ(changed.exit_code, 2) << changed.output << changed.err;
  EXPECT_NE(changed.err.find(ckpt), std::string::npos) << changed.err;
  EXPECT_NE(changed.err.find("content hash"), std::string::npos) << changed.err;
  EXPECT_FALSE(fs::exists(dir_ / "changed" / "summary.json"));  // nothing written
  // Another model: one stem fewer.
  const auto smaller = run(sc, dir_ / "smaller", 1, {"--resume", ckpt, "--set", "stems.1.count=5"});
  EXPECT_EQ(smaller.exit_code, 2);
  EXPECT_NE(smaller.err.find("12 stems, this one 11"), std::string::npos) << smaller.err;
  // --from takes the stems into another scenario, but not into other stems.
  const auto other_stems = run(sc, dir_ / "other", 1, {"--from", ckpt, "--set", "stems.1.length=0.03"});
  EXPECT_EQ(other_stems.exit_code, 2);
  EXPECT_NE(other_stems.err.find("stems"), std::string::npos) << other_stems.err;
  // A checkpoint of another stemsim version.
  stemsim::Checkpoint old = stemsim::read_checkpoint(ckpt);
  old.header.version = "0.0.9";
  stemsim::write_checkpoint(dir_ / "old.ckpt", old);
  const auto other_version = run(sc, dir_ / "old", 1, {"--resume", (dir_ / "old.ckpt").string()});
  EXPECT_EQ(other_version.exit_code, 2);
  EXPECT_NE(other_version.err.find("written by stemsim 0.0.9"), std::string::npos) << other_version.err;
  // A cut file.
  const std::string bytes = read_text(ckpt);
  stemsim::test::write_text(dir_ / "cut.ckpt", bytes.substr(0, bytes.size() / 2));
  const auto cut = run(sc, dir_ / "cut", 1, {"--resume", (dir_ / "cut.ckpt").string()});
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_NE(cut.err.find("truncated"), std::string::npos) << cut.err;
  // Only output.checkpoint_every may change: it changes no result.
  const auto every = run(sc, dir_ / "every", 1,
                         {"--resume", ckpt, "--set", "output.checkpoint_every=0.005"});
  EXPECT_EQ(every.exit_code, 0) << every.err;
}

TEST_F(Restart, FromCheckpointStartsAnotherScenarioFromTheCrushedStems) {
  const fs::path sc = scenario(0.021, 0.02);
  const fs::path full = dir_ / "full";
  ASSERT_EQ(run(sc, full, 1).exit_code, 0);
  const stemsim::Checkpoint c = stemsim::read_checkpoint(checkpoint_file(full, 1));
  // Another scenario: the plate held open for a short while.
  dir_.write("open.csv", "time,position\n0,0.004\n1,0.004\n");
  std::string text = read_text(sc);
  text.replace(text.find("press.csv"), 9, "open.csv");
  text.replace(text.find("duration: 0.021"), 15, "duration: 0.0005");
  const fs::path other = dir_.write("other.yaml", text);
  const auto fresh = run(other, dir_ / "fresh", 1);
  const auto from = run(other, dir_ / "from", 1, {"--from", checkpoint_file(full, 1).string()});
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  ASSERT_EQ(from.exit_code, 0) << from.err;
  // The stems keep their history (the fresh ones have none) and start where they were.
  const auto fs_ = summary_of(dir_ / "fresh"), ff = summary_of(dir_ / "from");
  EXPECT_EQ(fs_["damaged_length_fraction"].get<double>(), 0.0);
  // Equal segments, equal stations: the damaged length fraction is that of damaged stations.
  const auto& damaged = c.simulation.state.damaged;
  const double at_checkpoint = static_cast<double>(std::count(damaged.begin(), damaged.end(), 1)) /
                               static_cast<double>(damaged.size());
  EXPECT_GT(at_checkpoint, 0.0);
  // Damage never heals (the straws, still moving, may crack further at their crossings).
  EXPECT_GE(ff["damaged_length_fraction"].get<double>(), at_checkpoint - 1e-12);
  EXPECT_NE(read_text(dir_ / "fresh" / "stems.csv"), read_text(dir_ / "from" / "stems.csv"));
  EXPECT_EQ(ff["simulated_time"].get<double>(), fs_["simulated_time"].get<double>());
  EXPECT_GT(c.simulation.state.time, 0.0);
}

TEST_F(Restart, SigkillAfterTheFirstCheckpointLeavesWholeOutputs) {
  const fs::path sc = scenario(10.0, 0.005);  // far longer than the test waits
  const fs::path out = dir_ / "killed";
  const pid_t pid = spawn(sc, out);
  ASSERT_TRUE(wait_for(checkpoint_file(out, 1), pid)) << read_text(out.string() + ".log");
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), -SIGKILL);
  expect_whole_csv_lines(read_text(out / "sensors.csv"));
  const auto summary = summary_of(out);  // parses
  EXPECT_EQ(summary["complete"], false);
  EXPECT_GT(summary["steps"].get<double>(), 0);
  expect_valid_pvd(out / "vtk" / "stems.pvd");
  expect_valid_pvd(out / "vtk" / "links.pvd");
}

TEST_F(Restart, SigtermEndsWithEverythingWrittenAndACheckpointThatResumes) {
  const fs::path sc = scenario(0.05, 0.005);
  const fs::path full = dir_ / "full", stopped = dir_ / "stopped";
  ASSERT_EQ(run(sc, full, 1).exit_code, 0);
  const pid_t pid = spawn(sc, stopped);
  ASSERT_TRUE(wait_for(checkpoint_file(stopped, 1), pid));
  ::kill(pid, SIGTERM);
  const int code = wait_exit(pid);
  const std::string log = read_text(stopped.string() + ".log");
  ASSERT_EQ(code, 4) << log;  // README: exit 4, stopped by a signal
  EXPECT_NE(log.find("stopped by SIGTERM"), std::string::npos) << log;
  const auto summary = summary_of(stopped);
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["stopped"], "SIGTERM");
  EXPECT_TRUE(fs::exists(stopped / "stems.csv"));
  expect_whole_csv_lines(read_text(stopped / "sensors.csv"));
  expect_valid_pvd(stopped / "vtk" / "stems.pvd");
  // The last checkpoint is the stop's: resuming from it finishes the run as if never stopped.
  int last = 1;
  while (fs::exists(checkpoint_file(stopped, last + 1))) ++last;
  const stemsim::CheckpointHeader h = stemsim::read_checkpoint_header(checkpoint_file(stopped, last));
  EXPECT_EQ(h.step, summary["steps"].get<std::int64_t>());
  const auto resumed = run(sc, stopped, 1, {"--resume", checkpoint_file(stopped, last).string()});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_text(full / "sensors.csv"), read_text(stopped / "sensors.csv"));
  EXPECT_EQ(read_text(full / "stems.csv"), read_text(stopped / "stems.csv"));
  EXPECT_EQ(without_wall_time(summary_of(full)), without_wall_time(summary_of(stopped)));
}

}  // namespace
