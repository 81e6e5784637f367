#include "fit/params_yaml.hpp"

#include <fmt/format.h>

#include <sstream>

namespace stemsim {

namespace {

std::string num(double v) { return fmt::format("{:.8g}", v); }

std::size_t points_of(const ContactFit& fit, BranchKind kind) {
  std::size_t n = 0;
  for (const Branch& b : fit.branches)
    if (b.kind == kind) n += b.end - b.begin;
  return n;
}

}  // namespace

std::string fit_summary_text(const ContactFit& fit, const FitReportContext& c) {
  const FitOptions& o = c.options;
  std::ostringstream s;
  s << fmt::format("test: {}, sample length L = {} m", test_kind_name(o.mapping.kind),
                   num(o.mapping.sample_length));
  if (o.outer_diameter > 0.0)
    s << fmt::format(", D = {} m, t = {} m", num(o.outer_diameter), num(o.wall_thickness));
  s << "\n";
  s << fmt::format("per contact (physics.md §2): d = {} / 2, f = F / L\n",
                   o.mapping.kind == TestKind::Plate ? "gap reduction" : "overlap");
  s << fmt::format("rows: {} (virgin {}, unloading {}, reloading {}), unloading branches: {}\n",
                   fit.force.size(), points_of(fit, BranchKind::Virgin),
                   points_of(fit, BranchKind::Unloading), points_of(fit, BranchKind::Reloading),
                   fit.cycles);
  s << fmt::format("virgin curve:   R^2 = {:.6f}, RMSE = {:.4g} N ({} points)\n", fit.virgin.r2,
                   fit.virgin.rmse, fit.virgin.points);
  s << fmt::format("whole history:  R^2 = {:.6f}, RMSE = {:.4g} N ({} points)\n", fit.overall.r2,
                   fit.overall.rmse, fit.overall.points);
  s << fmt::format(
      "curve: k_e = {} N/m^2, f_y = {} N/m, k_p = {} N/m^2, d_touch = {} m, "
      "k_d = {} N/m^2{}\n",
      num(fit.curve.k_e), num(fit.curve.f_y), num(fit.curve.k_p), num(fit.curve.d_touch),
      num(fit.curve.k_d), fit.touch_fitted ? "" : " (d_touch, k_d not fitted)");
  s << fmt::format("plasticity: elastic_limit = {} m, lambda_p = {}, unload_exponent = {}{}\n",
                   num(fit.plasticity.elastic_limit), num(fit.plasticity.lambda_p),
                   num(fit.plasticity.unload_exponent),
                   fit.plasticity_fitted ? "" : " (defaults, not fitted)");
  for (const auto& note : fit.notes) s << "note: " << note << "\n";
  return s.str();
}

std::string contact_params_yaml(const ContactFit& fit, const FitReportContext& c) {
  std::ostringstream y;
  y << fmt::format("# Contact parameters fitted by `stemsim fit` (stemsim {}) from\n",
                   STEMSIM_VERSION);
  y << "#   " << c.measurement_file << "\n";
  std::istringstream summary(fit_summary_text(fit, c));
  for (std::string line; std::getline(summary, line);) y << "# " << line << "\n";
  y << "# Not measured by a quasi-static compression test; add by hand if needed:\n";
  y << "#   damage: {crack_deformation: 8.0e-4, bending_factor: 0.1}\n";
  y << "#   damping: {restitution: 0.5}\n";
  y << "model: plastic\n";
  y << "loading:\n";
  y << fmt::format("  curve: {{k_e: {}, f_y: {}, k_p: {}, d_touch: {}, k_d: {}}}\n",
                   num(fit.curve.k_e), num(fit.curve.f_y), num(fit.curve.k_p),
                   num(fit.curve.d_touch), num(fit.curve.k_d));
  y << "  # N/m^2, N/m, N/m^2, m, N/m^2 (per contact)\n";
  y << fmt::format("plasticity: {{elastic_limit: {}, lambda_p: {}, unload_exponent: {}}}\n",
                   num(fit.plasticity.elastic_limit), num(fit.plasticity.lambda_p),
                   num(fit.plasticity.unload_exponent));
  return y.str();
}

}  // namespace stemsim
