// Load-driven joints through the command line (README "Load-driven joints"): bad laws and a
// load-driven link without <inertial> are exit 2 naming the file and key; a run with a spring
// joint pressing a bed resumes from a checkpoint bit-identically; summary.json reports where
// the joint ended and sensors.csv has the plate as a load cell.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "load_driven_rig.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {
namespace {

namespace fs = std::filesystem;

void expect_mentions(const std::string& text, const std::vector<std::string>& parts) {
  for (const std::string& p : parts) EXPECT_NE(text.find(p), std::string::npos) << p << " in: " << text;
}

class LoadDrivenCli : public ::testing::Test {
 protected:
  fs::path scenario(const LoadDrivenRig& rig) {
    const fs::path urdf = dir_.write("press.urdf", load_driven_urdf(rig));
    return dir_.write("press.yaml", load_driven_scenario(rig, urdf.string()));
  }
  CliResult run(const fs::path& sc, const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"run", sc.string(), "--quiet", "--threads", "1", "--out",
                                     out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_stemsim_args(args);
  }
  TempDir dir_{"load-driven-cli"};
};

TEST_F(LoadDrivenCli, NegativeSpringStiffnessOrDampingIsExit2NamingTheScenarioKey) {
  for (const auto& [profile, key] :
       std::vector<std::pair<std::string, std::string>>{
           {"{type: spring, k: -100, preload: -5}", "motion.0.profile.k"},
           {"{type: spring, k: 100, damping: -1}", "motion.0.profile.damping"},
           {"{type: force, force: .inf}", "motion.0.profile.force"}}) {
    LoadDrivenRig rig;
    rig.profile = profile;
    const fs::path sc = scenario(rig);
    const CliResult r = run_stemsim_args({"check", sc.string()});
    EXPECT_EQ(r.exit_code, 2) << profile << r.output << r.err;
    // The profile is on line 5 of the scenario.
    expect_mentions(r.err, {sc.string() + ":5:", key});
  }
}

TEST_F(LoadDrivenCli, LoadDrivenLinkWithoutInertialIsExit2NamingTheUrdfLinkAndInertial) {
  LoadDrivenRig rig;
  rig.inertial = "";
  rig.profile = "{type: force, force: -5}";
  const fs::path sc = scenario(rig);
  const CliResult r = run(sc, dir_ / "out");
  EXPECT_EQ(r.exit_code, 2) << r.output << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
  expect_mentions(r.err, {(dir_ / "press.urdf").string(), "link[top_plate].inertial",
                          "no <inertial> element", "top_plate_slide"});
  // A zero mass likewise, and the shipped press (no <inertial>) cannot follow a load.
  rig.inertial = "<inertial><mass value=\"0\"/><inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" "
                 "ixz=\"0\" iyz=\"0\"/></inertial>";
  const CliResult zero = run_stemsim_args({"check", scenario(rig).string()});
  EXPECT_EQ(zero.exit_code, 2) << zero.output << zero.err;
  expect_mentions(zero.err, {"press.urdf:", "link[top_plate].inertial", "mass 0"});
}

nlohmann::json without_wall_time(nlohmann::json j) {
  for (const char* key : {"wall_time", "stage_time", "segment_steps_per_second"}) j.erase(key);
  return j;
}

TEST_F(LoadDrivenCli, ResumedRunWithASpringJointIsBitIdentical) {
  LoadDrivenRig rig;
  rig.bed = true;
  rig.profile = "{type: spring, k: 2000, damping: 40, preload: -8}";
  rig.gravity = "[0, 0, -9.81]";
  rig.time_step = "auto";
  rig.duration = 0.02;
  rig.every = 0.0005;
  rig.output_extra = "  checkpoint_every: 0.008\n";
  const fs::path sc = scenario(rig);
  const fs::path full = dir_ / "full", resumed = dir_ / "resumed";
  const CliResult a = run(sc, full);
  ASSERT_EQ(a.exit_code, 0) << a.output << a.err;
  const fs::path ckpt = full / "checkpoints" / "checkpoint-000001.ckpt";
  ASSERT_TRUE(fs::exists(ckpt));
  const CliResult b = run(sc, resumed, {"--resume", ckpt.string()});
  ASSERT_EQ(b.exit_code, 0) << b.output << b.err;

  const std::string sensors = read_text(full / "sensors.csv");
  EXPECT_EQ(sensors, read_text(resumed / "sensors.csv"));
  const auto summary = nlohmann::json::parse(read_text(full / "summary.json"));
  EXPECT_EQ(without_wall_time(summary),
            without_wall_time(nlohmann::json::parse(read_text(resumed / "summary.json"))));

  // The plate is a load cell with its position, and the joint moved (pressed into the bed).
  EXPECT_EQ(sensors.rfind("time,top_plate.position,top_plate.fx", 0), 0u) << sensors.substr(0, 200);
  const auto& joint = summary["extra"]["load_driven_joints"]["top_plate_slide"];
  ASSERT_TRUE(joint.is_object()) << summary.dump(2);
  EXPECT_LT(joint["final_position"].get<double>(), 0.0);
  EXPECT_TRUE(joint["final_velocity"].is_number());
  EXPECT_GT(summary["peak_force"]["top_plate"].get<double>(), 5.0);
}

}  // namespace
}  // namespace stemsim::test
