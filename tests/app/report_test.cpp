// The HTML reports of regress and sweep, opened in headless Chromium (check_report.py): the
// table has the right rows and every plot drew. Chromium missing is a failure, not a skip.
#include <gtest/gtest.h>

#include "regress_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace stemsim::test;

TEST(Report, RegressReportRendersInChromiumWithRowsAndPlots) {
  TempDir dir("report");
  dir.write("s/a.yaml", tiny_plate("plate-a",
                                   "expect:\n  - {metric: peak_force.top_plate, value: 40, rel_tol: 0.05}\n"
                                   "  - {curve: top_plate.fz, x: time, reference: ref.csv, rms_tol: 0.01}\n"));
  dir.write("s/b.yaml", tiny_cantilever("cantilever-b",
                                        "expect:\n  - {metric: probes.tip.dz, min: 0}\n"));  // fails: dz < 0
  const fs::path html = dir / "report" / "regress.html";
  const std::string args = (dir / "s").string() + " --quiet --out " + (dir / "out").string();
  // --update writes ref.csv and the value; the range (bounds, kept) still fails.
  ASSERT_EQ(run_stemsim("regress " + args + " --update").exit_code, 1);
  const CliResult r = run_stemsim("regress " + args + " --report " + html.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const std::string text = read_text(html);
  EXPECT_EQ(text.find("http://"), text.find("http://www.w3.org/2000/svg"))
      << "no network resources";
  EXPECT_EQ(text.find("https://"), std::string::npos);
  // 3 rows (2 pass, 1 fail); plots: the plate's force plot and its golden-curve overlay.
  const CliResult check = run_script("check_report.py", html.string() + " 3 2 1");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("plots 2,"), std::string::npos) << check.output;
}

TEST(Report, SweepReportRendersInChromiumWithEveryMetricAgainstEveryKey) {
  TempDir dir("report");
  const fs::path sc = dir.write("plate.yaml", tiny_plate("plate-sweep", ""));
  const fs::path html = dir / "sweep.html";
  const CliResult r = run_stemsim("sweep " + sc.string() +
                                  " --grid materials.wheat.contact.steel.k=1.0e5,2.0e5"
                                  " --grid simulation.duration=0.002,0.004,0.006 --jobs 2 --out " +
                                  (dir / "out").string() + " --report " + html.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CliResult check = run_script("check_report.py", html.string() + " 6 6 0");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
