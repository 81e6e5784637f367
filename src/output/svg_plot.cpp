#include "output/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/atomic_file.hpp"

namespace stemsim {
namespace {

// Tableau-10 colours, readable on white and distinct for the first series.
constexpr std::array<const char*, 10> kColours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                                  "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                                  "#bcbd22", "#17becf"};

// Plot area margins, px.
constexpr double kLeft = 90.0, kRight = 30.0, kTop = 50.0, kBottom = 65.0;

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// 1, 2, 5 or 10 times a power of ten near x; rounded to the nearest, or the next above.
double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  double nice = 10.0;
  if (round) {
    nice = fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0;
  } else {
    nice = fraction <= 1.0 ? 1.0 : fraction <= 2.0 ? 2.0 : fraction <= 5.0 ? 5.0 : 10.0;
  }
  return nice * std::pow(10.0, exponent);
}

std::string tick_label(double value, double step) {
  if (std::abs(value) < 1e-9 * step) value = 0.0;
  return fmt::format("{:.6g}", value);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// Maps data coordinates to pixels inside the plot area.
struct Frame {
  AxisTicks x, y;
  double left, right, top, bottom;  // px
  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * (right - left); }
  double py(double v) const { return bottom - (v - y.lo) / (y.hi - y.lo) * (bottom - top); }
};

std::string axes_and_grid(const Frame& f) {
  std::string out = "<g class=\"grid\" stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (double v : f.x.values) {
    out += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/>\n",
                       f.px(v), f.top, f.bottom);
  }
  for (double v : f.y.values) {
    out += fmt::format("<line x1=\"{1:.2f}\" y1=\"{0:.2f}\" x2=\"{2:.2f}\" y2=\"{0:.2f}\"/>\n",
                       f.py(v), f.left, f.right);
  }
  out += "</g>\n";
  out += fmt::format(
      "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" "
      "stroke=\"#333333\" stroke-width=\"1\"/>\n",
      f.left, f.top, f.right - f.left, f.bottom - f.top);
  out += "<g class=\"ticks\" font-size=\"12\" fill=\"#333333\">\n";
  for (double v : f.x.values) {
    out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n",
                       f.px(v), f.bottom + 18.0, tick_label(v, f.x.step));
  }
  for (double v : f.y.values) {
    out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n",
                       f.left - 6.0, f.py(v) + 4.0, tick_label(v, f.y.step));
  }
  out += "</g>\n";
  return out;
}

std::string series_paths(const Frame& f, const PlotSeries& s, const char* colour) {
  std::string out = fmt::format("<g class=\"series\" clip-path=\"url(#plot-area)\">\n");
  const bool line = s.style != PlotSeries::Style::Markers;
  const bool markers = s.style != PlotSeries::Style::Line;
  std::string points;
  auto flush = [&] {
    if (line && !points.empty()) {
      out += fmt::format(
          "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\" "
          "stroke-linejoin=\"round\" points=\"{}\"/>\n",
          colour, points);
    }
    points.clear();
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    const double px = f.px(s.x[i]), py = f.py(s.y[i]);
    points += fmt::format("{}{:.2f},{:.2f}", points.empty() ? "" : " ", px, py);
    if (markers) {
      out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", px, py,
                         colour);
    }
  }
  flush();
  return out + "</g>\n";
}

// Number of data points that would fall under a box at (x, y) of the given size, px.
std::size_t points_under(const Frame& f, const std::vector<PlotSeries>& series, double x, double y,
                         double width, double height) {
  std::size_t count = 0;
  for (const PlotSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double px = f.px(s.x[i]), py = f.py(s.y[i]);
      count += px >= x && px <= x + width && py >= y && py <= y + height ? 1 : 0;
    }
  }
  return count;
}

// Legend box in the inner corner of the plot area that hides the fewest data points.
std::string legend(const Frame& f, const std::vector<PlotSeries>& series) {
  if (series.empty()) return "";
  std::size_t longest = 0;
  for (const PlotSeries& s : series) longest = std::max(longest, s.name.size());
  const double width = 40.0 + 7.0 * static_cast<double>(longest);
  const double height = 8.0 + 18.0 * static_cast<double>(series.size());
  double x = f.right - width - 8.0, y = f.top + 8.0;
  std::size_t hidden = points_under(f, series, x, y, width, height);
  for (const double cx : {f.left + 8.0, f.right - width - 8.0}) {
    for (const double cy : {f.top + 8.0, f.bottom - height - 8.0}) {
      const std::size_t n = points_under(f, series, cx, cy, width, height);
      if (n < hidden) {
        hidden = n;
        x = cx;
        y = cy;
      }
    }
  }
  std::string out = fmt::format(
      "<g class=\"legend\" font-size=\"12\">\n<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" "
      "height=\"{:.2f}\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n",
      x, y, width, height);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double row = y + 14.0 + 18.0 * static_cast<double>(i);
    const char* colour = kColours[i % kColours.size()];
    if (series[i].style == PlotSeries::Style::Markers) {
      out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", x + 18.0,
                         row - 4.0, colour);
    } else {
      out += fmt::format(
          "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
          "stroke-width=\"2\"/>\n",
          x + 8.0, row - 4.0, x + 28.0, row - 4.0, colour);
    }
    out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", x + 34.0, row,
                       xml_escape(series[i].name));
  }
  return out + "</g>\n";
}

}  // namespace

AxisTicks nice_ticks(double data_lo, double data_hi, int target) {
  if (!std::isfinite(data_lo) || !std::isfinite(data_hi) || data_lo > data_hi) {
    data_lo = 0.0;
    data_hi = 1.0;
  }
  if (data_hi - data_lo <= 1e-12 * std::max(std::abs(data_lo), std::abs(data_hi))) {
    const double half = data_lo != 0.0 ? 0.5 * std::abs(data_lo) : 0.5;
    data_lo -= half;
    data_hi += half;
  }
  target = std::max(target, 2);
  const double range = nice_number(data_hi - data_lo, false);
  AxisTicks t;
  t.step = nice_number(range / (target - 1), true);
  t.lo = std::floor(data_lo / t.step) * t.step;
  t.hi = std::ceil(data_hi / t.step) * t.step;
  const auto count = static_cast<int>(std::lround((t.hi - t.lo) / t.step));
  for (int i = 0; i <= count; ++i) t.values.push_back(t.lo + i * t.step);
  return t;
}

std::string svg_line_plot(const PlotSpec& spec) {
  Range xr, yr;
  for (const PlotSeries& s : spec.series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument(fmt::format("plot '{}': series '{}' has {} x and {} y values",
                                              spec.title, s.name, s.x.size(), s.y.size()));
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
    }
  }
  const double w = std::max(spec.width, 200), h = std::max(spec.height, 150);
  const Frame f{
      nice_ticks(xr.lo, xr.hi), nice_ticks(yr.lo, yr.hi), kLeft, w - kRight, kTop, h - kBottom};
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\">\n"
      "<title>{2}</title>\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<defs><clipPath id=\"plot-area\"><rect x=\"{3:.2f}\" y=\"{4:.2f}\" width=\"{5:.2f}\" "
      "height=\"{6:.2f}\"/></clipPath></defs>\n",
      w, h, xml_escape(spec.title), f.left, f.top, f.right - f.left, f.bottom - f.top);
  out += fmt::format(
      "<text class=\"title\" x=\"{:.2f}\" y=\"30\" text-anchor=\"middle\" font-size=\"16\" "
      "font-weight=\"bold\">{}</text>\n",
      0.5 * w, xml_escape(spec.title));
  out += axes_and_grid(f);
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    out += series_paths(f, spec.series[i], kColours[i % kColours.size()]);
  }
  out += legend(f, spec.series);
  out += fmt::format(
      "<text class=\"x-label\" x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" "
      "font-size=\"14\">{}</text>\n",
      0.5 * (f.left + f.right), h - 20.0, xml_escape(spec.x_label));
  const double yc = 0.5 * (f.top + f.bottom);
  out += fmt::format(
      "<text class=\"y-label\" x=\"25\" y=\"{0:.2f}\" text-anchor=\"middle\" font-size=\"14\" "
      "transform=\"rotate(-90 25 {0:.2f})\">{1}</text>\n",
      yc, xml_escape(spec.y_label));
  return out + "</svg>\n";
}

void write_svg(const std::filesystem::path& path, const std::string& svg) {
  write_file_atomically(path, svg);
}

}  // namespace stemsim
