// Issue 3 / interface.md: a bad machine through the command line (malformed XML, a missing
// mesh file, an unknown joint in `motion`, a motion past the joint's URDF limit, a <mimic> of
// an unknown joint or in a cycle, a motion given to a mimic joint) exits with code 2 and a message
// on stderr that names the file and line, the element or key, and the reason; nothing is written.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

namespace stemsim::test {
namespace {

namespace fs = std::filesystem;

void expect_mentions(const std::string& text, const std::vector<std::string>& parts) {
  for (const std::string& p : parts)
    EXPECT_NE(text.find(p), std::string::npos) << p << " in: " << text;
}

/// `stemsim run` of data/`scenario` exits with code 2, writes no outputs, and its message on
/// stderr contains every one of `parts`.
void expect_refused(const std::string& scenario, const std::vector<std::string>& parts) {
  TempDir dir("bad-urdf");
  const CliResult r = run_stemsim_args(
      {"run", (data_dir() / scenario).string(), "--out", (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << scenario;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json")) << scenario;
  expect_mentions(r.err, parts);
}

TEST(BadUrdfCli, MalformedXmlNamesTheUrdfLineElementAndParserReason) {
  const std::string urdf = (data_dir() / "malformed.urdf").string();
  // Line 10 holds the misspelt end tag of <link name="base_plate">.
  expect_refused("malformed-urdf.yaml", {urdf + ":10:", "link[base_plate]",
                                         "expected well-formed XML", "Error reading end tag"});
}

TEST(BadUrdfCli, MissingMeshNamesTheUrdfLinkElementAndPath) {
  const std::string urdf = (data_dir() / "missing-mesh.urdf").string();
  expect_refused("missing-mesh.yaml", {urdf + ":14:", "link[top_plate].collision.geometry.mesh",
                                       "meshes/no-such-plate.stl", "does not exist"});
}

TEST(BadUrdfCli, UnknownJointInMotionNamesTheScenarioKeyAndTheKnownJoints) {
  const std::string scenario = (data_dir() / "unknown-joint.yaml").string();
  expect_refused("unknown-joint.yaml", {scenario + ":7:", "motion.1.joint", "plunger_slide",
                                        "a movable joint of", "top_plate_slide"});
}

TEST(BadUrdfCli, MotionPastTheJointLimitNamesTheKeyTheLimitAndWhenItIsReached) {
  const std::string scenario = (data_dir() / "beyond-limit.yaml").string();
  // -0.005 m/s for 1 s: -0.005 m at t = 1 s, below the lower limit -0.0035 m.
  expect_refused("beyond-limit.yaml",
                 {scenario + ":7:", "motion.0.profile", "top_plate_slide", "plate-press.urdf",
                  "[-0.0035, 0.05] m", "-0.005 m at t = 1 s"});
}

TEST(BadUrdfCli, MimicOfAnUnknownJointNamesTheMimicElement) {
  // Line 37: side_plate_slide's <mimic joint="plunger_slide">; far_plate_slide's chain ends
  // there too, but the error names the element that is wrong.
  const std::string urdf = (data_dir() / "mimic-unknown.urdf").string();
  expect_refused("mimic-unknown.yaml", {urdf + ":37:", "joint[side_plate_slide].mimic.joint",
                                        "\"plunger_slide\", no such joint"});
}

TEST(BadUrdfCli, CycleOfMimicsIsRefused) {
  // side_plate_slide mimics far_plate_slide, which mimics side_plate_slide.
  expect_refused("mimic-cycle.yaml",
                 {(data_dir() / "mimic-cycle.urdf").string() + ":", ".mimic.joint",
                  "ends at a joint that mimics none", "a cycle"});
}

TEST(BadUrdfCli, MotionOfAMimicJointNamesItsSource) {
  const std::string scenario = (data_dir() / "mimic-driven.yaml").string();
  expect_refused("mimic-driven.yaml", {scenario + ":6:", "motion.0.joint",
                                       "side_plate_slide follows top_plate_slide by its <mimic>",
                                       "give the motion to top_plate_slide"});
}

TEST(BadUrdfCli, MotionThatTakesAMimicPastItsLimitNamesTheMimic) {
  // The top plate at +2 mm/s for 20 s reaches 0.04 m, inside its own limits; its mimic
  // side_plate_slide = -2 x + 1 mm reaches -0.079 m, past its -0.05 m.
  const std::string scenario = (data_dir() / "mimic-beyond.yaml").string();
  expect_refused("mimic-beyond.yaml", {scenario + ":7:", "motion.0.profile",
                                       "side_plate_slide (it mimics top_plate_slide)",
                                       "[-0.05, 0.05] m", "-0.079 m at t = 20 s"});
}

TEST(BadUrdfCli, CheckRejectsTheSameInputsWithCode2) {
  for (const char* scenario :
       {"malformed-urdf.yaml", "missing-mesh.yaml", "unknown-joint.yaml", "beyond-limit.yaml",
        "mimic-unknown.yaml", "mimic-cycle.yaml", "mimic-driven.yaml", "mimic-beyond.yaml"}) {
    const CliResult r = run_stemsim_args({"check", (data_dir() / scenario).string()});
    EXPECT_EQ(r.exit_code, 2) << scenario;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << scenario << ": " << r.err;
  }
}

}  // namespace
}  // namespace stemsim::test
