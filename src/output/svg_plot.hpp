#pragma once
// A small, dependency-free SVG line chart: title, axis labels (with units), nice tick numbers,
// grid, several series and a legend. Used for force vs displacement per link and for measured
// vs fitted curves of `stemsim fit`.
#include <filesystem>
#include <string>
#include <vector>

namespace stemsim {

struct PlotSeries {
  enum class Style { Line, Markers, LineAndMarkers };
  std::string name;          // legend text
  std::vector<double> x, y;  // same length; non-finite points break the line
  Style style = Style::Line;
};

struct PlotSpec {
  std::string title;
  std::string x_label;  // with unit, e.g. "displacement (mm)"
  std::string y_label;  // with unit, e.g. "force (N)"
  std::vector<PlotSeries> series;
  int width = 720;   // px
  int height = 480;  // px
};

/// Axis ticks at "nice" numbers (1, 2, 5 times a power of ten) covering [lo, hi].
struct AxisTicks {
  double lo = 0.0, hi = 1.0;  // axis range, multiples of step, covering the data
  double step = 0.2;
  std::vector<double> values;  // lo, lo + step, ..., hi
};

/// About `target` ticks covering [data_lo, data_hi] (Heckbert, "Nice numbers for graph
/// labels", Graphics Gems 1990). An empty or zero-width range is widened around its value.
AxisTicks nice_ticks(double data_lo, double data_hi, int target = 6);

/// The SVG document. Throws std::invalid_argument when a series' x and y differ in length.
std::string svg_line_plot(const PlotSpec& spec);

/// Writes `svg` to `path` atomically; throws naming the path on failure.
void write_svg(const std::filesystem::path& path, const std::string& svg);

}  // namespace stemsim
