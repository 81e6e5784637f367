// SVG plot: nice tick numbers cover the data; the document is well-formed XML (parsed back by
// python's xml.etree) with title, labels, one polyline per line series and a legend.
#include "output/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_util.hpp"

namespace stemsim {
namespace {

bool is_nice(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (std::abs(mantissa - m) < 1e-9) return true;
  }
  return false;
}

TEST(NiceTicks, CoverTheDataWithNiceSteps) {
  struct Case {
    double lo, hi;
  };
  for (const Case c : {Case{0, 0.93}, Case{-3.2, 47}, Case{1e-5, 3.7e-4}, Case{120, 121},
                       Case{-1e6, -2e5}, Case{0, 1e-3}}) {
    const AxisTicks t = nice_ticks(c.lo, c.hi);
    EXPECT_TRUE(is_nice(t.step)) << c.lo << " " << c.hi << " step " << t.step;
    EXPECT_LE(t.lo, c.lo);
    EXPECT_GE(t.hi, c.hi);
    EXPECT_LT(t.lo, c.lo + t.step);  // no empty tick interval below the data
    EXPECT_GT(t.hi, c.hi - t.step);
    EXPECT_GE(t.values.size(), 4u);
    EXPECT_LE(t.values.size(), 12u);
    EXPECT_NEAR(t.values.back(), t.hi, 1e-9 * t.step);
  }
  const AxisTicks t = nice_ticks(0.0, 0.93);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  EXPECT_DOUBLE_EQ(t.hi, 1.0);
  const AxisTicks flat = nice_ticks(5.0, 5.0);  // a constant series still gets an axis
  EXPECT_LT(flat.lo, 5.0);
  EXPECT_GT(flat.hi, 5.0);
}

PlotSpec force_plot() {
  PlotSpec spec;
  spec.title = "top_plate: force vs displacement <F & x>";
  spec.x_label = "displacement (mm)";
  spec.y_label = "force (N)";
  PlotSeries measured{"measured", {}, {}, PlotSeries::Style::Markers};
  PlotSeries fitted{"fitted", {}, {}, PlotSeries::Style::Line};
  PlotSeries unload{
      "unload", {0.9, 0.8, NAN, 0.5, 0.4}, {8, 6, 5, 2, 0}, PlotSeries::Style::LineAndMarkers};
  for (int i = 0; i <= 10; ++i) {
    measured.x.push_back(0.1 * i);
    measured.y.push_back(10.0 * std::sqrt(0.1 * i) + 0.1 * (i % 2));
    fitted.x.push_back(0.1 * i);
    fitted.y.push_back(10.0 * std::sqrt(0.1 * i));
  }
  spec.series = {measured, fitted, unload};
  return spec;
}

TEST(SvgPlot, IsWellFormedXmlWithTitleLabelsSeriesAndLegend) {
  test::TempDir dir("svg");
  const std::string svg = svg_line_plot(force_plot());
  write_svg(dir.path() / "force.svg", svg);
  const test::CliResult r =
      test::run_command(test::reader_command("svg", dir.path() / "force.svg"));
  const std::string& out = r.output;
  ASSERT_EQ(r.exit_code, 0) << out;
  // One polyline for "fitted", two for "unload" (split at the NaN), none for markers.
  EXPECT_NE(out.find("svg ok title=top_plate: force vs displacement <F & x> polylines=3"),
            std::string::npos)
      << out;
  EXPECT_NE(svg.find(">displacement (mm)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">force (N)</text>"), std::string::npos);
  for (const char* legend : {">measured</text>", ">fitted</text>", ">unload</text>"}) {
    EXPECT_NE(svg.find(legend), std::string::npos) << legend;
  }
  // x ticks 0, 0.2, ..., 1 and y ticks 0, 2, ..., 10 (data 0..10).
  for (const char* tick : {">0.2</text>", ">0.8</text>", ">1</text>", ">4</text>", ">10</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">0.60000000000000009</text>"), std::string::npos);
}

TEST(SvgPlot, LegendAvoidsTheData) {
  PlotSpec spec;
  PlotSeries rising{"densification", {}, {}, PlotSeries::Style::Markers};
  for (int i = 0; i <= 100; ++i) {  // fills the top-right corner, leaves the top-left empty
    rising.x.push_back(0.01 * i);
    rising.y.push_back(std::pow(0.01 * i, 4));
  }
  spec.series = {rising};
  const std::string svg = svg_line_plot(spec);
  const auto box = svg.find("<rect", svg.find("class=\"legend\""));
  ASSERT_NE(box, std::string::npos);
  const double x = std::stod(svg.substr(svg.find("x=\"", box) + 3));
  const double y = std::stod(svg.substr(svg.find("y=\"", box) + 3));
  EXPECT_LT(x, 0.5 * spec.width) << "legend should sit on the left";
  EXPECT_LT(y, 0.5 * spec.height) << "legend should sit at the top";
}

TEST(SvgPlot, EmptyPlotIsStillValid) {
  test::TempDir dir("svg_empty");
  write_svg(dir.path() / "empty.svg", svg_line_plot(PlotSpec{}));
  const test::CliResult r =
      test::run_command(test::reader_command("svg", dir.path() / "empty.svg"));
  const std::string& out = r.output;
  EXPECT_EQ(r.exit_code, 0) << out;
}

TEST(SvgPlot, SeriesWithUnequalLengthsIsRejected) {
  PlotSpec spec;
  spec.series = {PlotSeries{"bad", {1, 2, 3}, {1, 2}}};
  EXPECT_THROW(svg_line_plot(spec), std::invalid_argument);
}

}  // namespace
}  // namespace stemsim
