#include "bulk/bulk_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bulk/faborode_fit.hpp"
#include "output/svg_plot.hpp"

namespace stemsim {

namespace {

struct LoadingFit {
  std::vector<std::size_t> samples;
  FaborodeFit fit;
};

LoadingFit fit_loading(const BulkSeries& s) {
  LoadingFit out;
  out.samples = loading_samples(s.density, s.pressure, s.pressing);
  std::vector<double> rho, p;
  for (const std::size_t i : out.samples) {
    rho.push_back(s.density[i]);
    p.push_back(s.pressure[i]);
  }
  out.fit = fit_faborode(rho, p);
  return out;
}

std::string phase_name(const std::vector<std::string>& names, int k) {
  return k >= 0 && k < static_cast<int>(names.size()) ? names[k] : std::to_string(k);
}

}  // namespace

std::vector<Relaxation> relaxations(const BulkSeries& s, const std::vector<std::string>& names) {
  std::vector<Relaxation> out;
  bool pressed = false;
  std::size_t i = 0;
  while (i < s.time.size()) {
    if (s.pressing[i]) {
      pressed = true;
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < s.time.size() && s.phase[j + 1] == s.phase[i] && !s.pressing[j + 1]) ++j;
    if (pressed && j > i) {
      // The hold starts at the last record of the compression (the same plate position).
      const std::size_t first = i > 0 && s.pressing[i - 1] ? i - 1 : i;
      Relaxation r;
      r.phase = phase_name(names, s.phase[i]);
      r.start = s.time[first];
      r.end = s.time[j];
      r.start_pressure = s.pressure[first];
      r.end_pressure = s.pressure[j];
      r.remaining = r.start_pressure != 0.0 ? r.end_pressure / r.start_pressure : 0.0;
      r.density = s.density[j];
      const double half = r.start_pressure - 0.5 * (r.start_pressure - r.end_pressure);
      for (std::size_t k = first; k <= j; ++k) {
        if (s.pressure[k] <= half) {
          r.half_time = s.time[k] - r.start;
          break;
        }
      }
      out.push_back(r);
    }
    i = j + 1;
  }
  return out;
}

nlohmann::json bulk_summary(const BulkSeries& s, const std::vector<std::string>& names) {
  nlohmann::json out = nlohmann::json::object();
  if (s.time.empty()) return out;
  out["bulk_density"] = s.density.back();
  double peak = 0.0, densest = 0.0;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    peak = std::max(peak, s.pressure[i]);
    densest = std::max(densest, s.density[i]);
  }
  // Density at the start of pressing: the settled bed.
  double settled = s.density.front();
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.pressing[i]) {
      settled = s.density[i];
      break;
    }
  }
  out["bulk"] = {{"peak_pressure", peak},
                 {"max_density", densest},
                 {"settled_density", settled},
                 {"final_pressure", s.pressure.back()}};
  const LoadingFit lf = fit_loading(s);
  if (lf.fit.ok) {
    out["faborode"] = {{"K0", lf.fit.K0},
                       {"b", lf.fit.b},
                       {"rho0", lf.fit.rho0},
                       {"r2", lf.fit.r2},
                       {"rmse", lf.fit.rmse},
                       {"points", lf.fit.points},
                       {"density_min", s.density[lf.samples.front()]},
                       {"density_max", s.density[lf.samples.back()]}};
  }
  nlohmann::json relax = nlohmann::json::array();
  for (const Relaxation& r : relaxations(s, names)) {
    relax.push_back({{"phase", r.phase},
                     {"start", r.start},
                     {"end", r.end},
                     {"start_pressure", r.start_pressure},
                     {"end_pressure", r.end_pressure},
                     {"remaining", r.remaining},
                     {"half_time", r.half_time},
                     {"density", r.density}});
  }
  if (!relax.empty()) out["relaxation"] = relax;
  return out;
}

void write_bulk_plots(const std::filesystem::path& out_dir, const BulkSeries& s,
                      const std::vector<std::string>& names) {
  if (s.time.empty()) return;
  PlotSpec spec;
  spec.title = "bulk pressure vs bulk density";
  spec.x_label = "bulk density (kg/m^3)";
  spec.y_label = "pressure on the plate (kPa)";
  PlotSeries run{"simulated (pressing)", {}, {}, PlotSeries::Style::Line};
  PlotSeries held{"simulated (held)", {}, {}, PlotSeries::Style::Markers};
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    PlotSeries& target = s.pressing[i] ? run : held;
    target.x.push_back(s.density[i]);
    target.y.push_back(1e-3 * s.pressure[i]);
  }
  spec.series.push_back(run);
  if (!held.x.empty()) spec.series.push_back(held);
  const LoadingFit lf = fit_loading(s);
  if (lf.fit.ok) {
    PlotSeries fit{fmt::format("Faborode fit K0 = {:.3g}, b = {:.3g}, rho0 = {:.3g} (R2 {:.3f})",
                               lf.fit.K0, lf.fit.b, lf.fit.rho0, lf.fit.r2),
                   {}, {}, PlotSeries::Style::Line};
    const double a = s.density[lf.samples.front()], b = s.density[lf.samples.back()];
    for (int k = 0; k <= 60; ++k) {
      const double rho = a + (b - a) * k / 60.0;
      fit.x.push_back(rho);
      fit.y.push_back(1e-3 * faborode_pressure(lf.fit.K0, lf.fit.b, lf.fit.rho0, rho));
    }
    spec.series.push_back(fit);
  }
  write_svg(out_dir / "bulk_pressure_density.svg", svg_line_plot(spec));

  const std::vector<Relaxation> holds = relaxations(s, names);
  if (holds.empty()) return;
  PlotSpec rspec;
  rspec.title = "relaxation at constant plate position";
  rspec.x_label = "time since the hold started (s)";
  rspec.y_label = "pressure on the plate (kPa)";
  for (const Relaxation& r : holds) {
    PlotSeries line{fmt::format("{} ({:.4g} kg/m^3)", r.phase, r.density), {}, {},
                    PlotSeries::Style::Line};
    for (std::size_t i = 0; i < s.time.size(); ++i) {
      if (s.time[i] < r.start || s.time[i] > r.end) continue;
      line.x.push_back(s.time[i] - r.start);
      line.y.push_back(1e-3 * s.pressure[i]);
    }
    rspec.series.push_back(line);
  }
  write_svg(out_dir / "bulk_relaxation.svg", svg_line_plot(rspec));
}

}  // namespace stemsim
