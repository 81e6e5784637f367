#include "fit/contact_fit.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "contact/plastic_curve_set.hpp"
#include "core/input_error.hpp"
#include "fit/law_replay.hpp"
#include "fit/plasticity_fit.hpp"
#include "fit/virgin_fit.hpp"

namespace stemsim {

namespace {

/// Some machines record compression as negative: flip a column whose largest magnitude is
/// negative.
bool make_compression_positive(std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (-*lo <= *hi) return false;
  for (double& v : values) v = -v;
  return true;
}

}  // namespace

ContactFit fit_contact(const Measurement& m, const FitOptions& o) {
  ContactFit fit;
  fit.displacement = m.displacement;
  fit.force = m.force;
  if (make_compression_positive(fit.displacement))
    fit.notes.push_back(
        fmt::format("'{}' is negative in compression: sign flipped", m.displacement_column));
  if (make_compression_positive(fit.force))
    fit.notes.push_back(
        fmt::format("'{}' is negative in compression: sign flipped", m.force_column));
  const int last_line = m.line.empty() ? 0 : m.line.back();
  if (!(*std::max_element(fit.force.begin(), fit.force.end()) > 0.0) ||
      !(*std::max_element(fit.displacement.begin(), fit.displacement.end()) > 0.0))
    throw InputError(m.file, last_line, m.force_column,
                     "a compression test: some rows with displacement > 0 and force > 0");

  const ContactMapping& map = o.mapping;
  std::vector<double> d(m.size()), f(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    d[i] = map.deformation(fit.displacement[i]);
    f[i] = map.force_per_length(fit.force[i]);
  }
  fit.branches = split_branches(d);

  std::vector<std::size_t> virgin_idx;
  std::vector<double> vd, vf;
  for (const Branch& b : fit.branches) {
    if (b.kind == BranchKind::Virgin)
      for (std::size_t i = b.begin; i < b.end; ++i) {
        virgin_idx.push_back(i);
        vd.push_back(d[i]);
        vf.push_back(f[i]);
      }
    if (b.kind == BranchKind::Unloading) ++fit.cycles;
  }
  if (vd.size() < 5 || !(*std::max_element(vd.begin(), vd.end()) > 0.0) ||
      !(*std::max_element(vf.begin(), vf.end()) > 0.0))
    throw InputError(m.file, last_line, m.displacement_column,
                     "at least 5 virgin loading rows (displacement past every earlier value) "
                     "with force > 0",
                     fmt::format("{}", vd.size()));

  const VirginFit vfit =
      fit_virgin_curve(vd, vf, VirginFitOptions{o.outer_diameter, o.wall_thickness});
  fit.curve = vfit.curve;
  fit.touch_fitted = vfit.touch_fitted;
  fit.notes.insert(fit.notes.end(), vfit.notes.begin(), vfit.notes.end());
  const VirginCurve virgin = VirginCurve::from_curve(fit.curve, SourceRef{});

  const PlasticityFit pfit = fit_plasticity(virgin, fit.curve, d, f, fit.branches);
  fit.plasticity = pfit.plasticity;
  fit.plasticity_fitted = pfit.fitted;
  fit.notes.insert(fit.notes.end(), pfit.notes.begin(), pfit.notes.end());

  const PlasticCurveSet law(virgin, fit.plasticity);
  const std::vector<double> fitted = replay_force_per_length(law, d);
  fit.predicted_force.resize(m.size());
  std::vector<double> virgin_force(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    fit.predicted_force[i] = map.force(fitted[i]);
    virgin_force[i] = map.force(virgin.force(d[i]));
  }
  fit.virgin = fit_quality(fit.force, virgin_force, virgin_idx);
  fit.overall = fit_quality(fit.force, fit.predicted_force);
  return fit;
}

}  // namespace stemsim
