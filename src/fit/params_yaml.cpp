#include "fit/params_yaml.hpp"

#include <fmt/format.h>

#include <sstream>

namespace stemsim {

namespace {

std::string num(double v) { return fmt::format("{:.8g}", v); }

/// "1.234e+06 +- 5.6e+03" (or the value alone when the error is 0: not fitted).
std::string with_error(double v, double se) {
  return se > 0.0 ? fmt::format("{:.6g} +- {:.2g}", v, se) : fmt::format("{:.6g}", v);
}

std::size_t points_of(const ContactFit& fit, BranchKind kind) {
  std::size_t n = 0;
  for (const Branch& b : fit.branches)
    if (b.kind == kind) n += b.end - b.begin;
  return n;
}

std::string curve_yaml(const CurveSpec& c) {
  return fmt::format("{{k_e: {}, f_y: {}, k_p: {}, d_touch: {}, k_d: {}}}", num(c.k_e), num(c.f_y),
                     num(c.k_p), num(c.d_touch), num(c.k_d));
}

std::string plasticity_yaml(const PlasticitySpec& p) {
  return fmt::format("{{elastic_limit: {}, lambda_p: {}, unload_exponent: {}}}",
                     num(p.elastic_limit), num(p.lambda_p), num(p.unload_exponent));
}

}  // namespace

std::string as_comments(const std::string& text) {
  std::ostringstream y;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) y << (line.empty() ? "#" : "# " + line) << "\n";
  return y.str();
}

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
  for (std::size_t k = 0; k < fit.branch_quality.size(); ++k) {
    const BranchQuality& b = fit.branch_quality[k];
    s << fmt::format("  branch {} {:<9}: R^2 = {:.6f}, RMSE = {:.4g} N ({} points)\n", k + 1,
                     branch_kind_name(b.kind), b.quality.r2, b.quality.rmse, b.quality.points);
  }
  const CurveSpec& v = fit.curve;
  const CurveSpec& e = fit.curve_se;
  s << "parameters (+- one standard error from the Jacobian at the optimum):\n";
  s << fmt::format(
      "curve: k_e = {} N/m^2, f_y = {} N/m, k_p = {} N/m^2, d_touch = {} m, "
      "k_d = {} N/m^2{}\n",
      with_error(v.k_e, e.k_e), with_error(v.f_y, e.f_y), with_error(v.k_p, e.k_p),
      with_error(v.d_touch, e.d_touch), with_error(v.k_d, e.k_d),
      fit.touch_fitted ? "" : " (d_touch, k_d not fitted)");
  const PlasticitySpec& p = fit.plasticity;
  const PlasticitySpec& pe = fit.plasticity_se;
  s << fmt::format("plasticity: elastic_limit = {} m, lambda_p = {}, unload_exponent = {}{}\n",
                   with_error(p.elastic_limit, pe.elastic_limit),
                   with_error(p.lambda_p, pe.lambda_p),
                   with_error(p.unload_exponent, pe.unload_exponent),
                   fit.plasticity_fitted ? "" : " (defaults, not fitted)");
  if (fit.damage.found)
    s << fmt::format("damage: crack_deformation = {} m (force drop {:.1f} %){}\n",
                     num(fit.damage.crack_deformation), 100.0 * fit.damage.relative_drop,
                     fit.damage.damaged_set ? ", damaged set fitted" : "");
  for (const auto& note : fit.notes) s << "note: " << note << "\n";
  return s.str();
}

std::string contact_block_yaml(const CurveSpec& curve, const PlasticitySpec& plasticity,
                               const DamageFit& damage) {
  std::ostringstream y;
  y << "model: plastic\n";
  y << "loading:\n";
  y << "  curve: " << curve_yaml(curve) << "\n";
  y << "  # N/m^2, N/m, N/m^2, m, N/m^2 (per contact)\n";
  y << "plasticity: " << plasticity_yaml(plasticity) << "\n";
  if (damage.found) {
    y << "damage:\n";
    y << "  crack_deformation: " << num(damage.crack_deformation) << "  # m, per contact\n";
    y << "  # bending_factor (joint stiffness once cracked) is not measured by this test\n";
    if (damage.damaged_set) {
      y << "  damaged:\n";
      y << "    loading: {curve: " << curve_yaml(damage.curve) << "}\n";
      y << "    plasticity: " << plasticity_yaml(damage.plasticity) << "\n";
    }
  }
  return y.str();
}

std::string contact_params_yaml(const ContactFit& fit, const FitReportContext& c) {
  std::ostringstream y;
  y << fmt::format("# Contact parameters fitted by `stemsim fit` (stemsim {}) from\n",
                   STEMSIM_VERSION);
  y << "#   " << c.measurement_file << "\n";
  y << as_comments(fit_summary_text(fit, c));
  y << "# Not measured by a quasi-static compression test; add by hand if needed:\n";
  if (!fit.damage.found) y << "#   damage: {crack_deformation: 8.0e-4, bending_factor: 0.1}\n";
  y << "#   damping: {restitution: 0.5}\n";
  y << contact_block_yaml(fit.curve, fit.plasticity, fit.damage);
  return y.str();
}

}  // namespace stemsim
