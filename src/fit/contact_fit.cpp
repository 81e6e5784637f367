#include "fit/contact_fit.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "contact/plastic_curve_set.hpp"
#include "core/input_error.hpp"
#include "fit/damage_detection.hpp"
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

/// The branches (or their parts) with points in [first, last].
std::vector<Branch> branches_within(const std::vector<Branch>& all, std::size_t first,
                                    std::size_t last) {
  std::vector<Branch> out;
  for (Branch b : all) {
    b.begin = std::max(b.begin, first);
    b.end = std::min(b.end, last + 1);
    if (b.end > b.begin) out.push_back(b);
  }
  return out;
}

/// Virgin points of `branches` as (d, f) lists.
void virgin_points(const std::vector<Branch>& branches, const std::vector<double>& d,
                   const std::vector<double>& f, std::vector<double>& vd, std::vector<double>& vf) {
  for (const Branch& b : branches)
    if (b.kind == BranchKind::Virgin)
      for (std::size_t i = b.begin; i < b.end; ++i) {
        vd.push_back(d[i]);
        vf.push_back(f[i]);
      }
}

constexpr std::size_t kMinVirginRows = 5;      // for a virgin curve
constexpr std::size_t kMinDamagedPoints = 10;  // loading points after a crack for a damaged set

/// Damage from the data (contact_fit.hpp): the crack and the damaged set after it.
void fit_damage(ContactFit& fit, const std::optional<ForceDrop>& drop, const std::vector<double>& d,
                const std::vector<double>& f, const VirginFitOptions& section) {
  if (!drop) {
    fit.notes.push_back(
        "no sudden force drop on loading: no crack seen, damage not fitted (the stems did not "
        "crack in this test)");
    return;
  }
  DamageFit& dm = fit.damage;
  dm.found = true;
  dm.crack_deformation = d[drop->peak];
  dm.relative_drop = drop->relative_drop;
  const std::vector<Branch> after = branches_within(fit.branches, drop->bottom + 1, d.size() - 1);
  std::vector<double> vd, vf;
  virgin_points(after, d, f, vd, vf);
  const std::string where = fmt::format(
      "crack: the force falls by {:.0f} % at a gap reduction of {:.4g} mm (crack_deformation "
      "{:.4g} m per contact)",
      100.0 * dm.relative_drop, 2e3 * dm.crack_deformation, dm.crack_deformation);
  if (vd.size() < kMinDamagedPoints || !(*std::max_element(vf.begin(), vf.end()) > 0.0)) {
    fit.notes.push_back(where + fmt::format("; only {} loading points after it: no damaged set "
                                            "(the intact set continues)",
                                            vd.size()));
    return;
  }
  const VirginFit v = fit_virgin_curve(vd, vf, section);
  dm.curve = v.curve;
  dm.damaged_set = true;
  const PlasticityFit p =
      fit_plasticity(VirginCurve::from_curve(dm.curve, SourceRef{}), dm.curve, d, f, after);
  dm.damaged_plasticity = p.fitted;
  dm.plasticity = p.fitted ? p.plasticity : fit.plasticity;
  fit.notes.push_back(
      where + fmt::format("; damaged set fitted on the {} loading points after it{} (its curve "
                          "below crack_deformation is an extrapolation, never used by a cracked "
                          "location)",
                          vd.size(), p.fitted ? " and their unloading" : ", intact plasticity"));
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
  for (const Branch& b : fit.branches)
    if (b.kind == BranchKind::Unloading) ++fit.cycles;

  // A crack splits the record: intact up to its peak, damaged after the fall.
  const std::optional<ForceDrop> drop = find_force_drop(d, f, fit.branches);
  const std::size_t intact_last = drop ? drop->peak : m.size() - 1;
  const std::vector<Branch> intact = branches_within(fit.branches, 0, intact_last);

  std::vector<double> vd, vf;
  virgin_points(intact, d, f, vd, vf);
  std::size_t rising = vd.empty() ? 0 : 1;  // virgin rows past every earlier displacement
  for (std::size_t i = 1, top = 0; i < vd.size(); ++i)
    if (vd[i] > vd[top]) {
      ++rising;
      top = i;
    }
  if (rising < kMinVirginRows || !(*std::max_element(vd.begin(), vd.end()) > 0.0) ||
      !(*std::max_element(vf.begin(), vf.end()) > 0.0))
    throw InputError(m.file, last_line, m.displacement_column,
                     fmt::format("at least {} rows whose displacement grows past every earlier "
                                 "value (virgin loading) with force > 0",
                                 kMinVirginRows),
                     fmt::format("{}", rising));

  const VirginFitOptions section{o.outer_diameter, o.wall_thickness};
  const VirginFit vfit = fit_virgin_curve(vd, vf, section);
  fit.curve = vfit.curve;
  fit.curve_se = vfit.standard_error;
  fit.touch_fitted = vfit.touch_fitted;
  fit.notes.insert(fit.notes.end(), vfit.notes.begin(), vfit.notes.end());
  const VirginCurve virgin = VirginCurve::from_curve(fit.curve, SourceRef{});

  const PlasticityFit pfit = fit_plasticity(virgin, fit.curve, d, f, intact);
  fit.plasticity = pfit.plasticity;
  fit.plasticity_se = pfit.standard_error;
  fit.plasticity_fitted = pfit.fitted;
  fit.notes.insert(fit.notes.end(), pfit.notes.begin(), pfit.notes.end());
  fit_damage(fit, drop, d, f, section);

  // Replay (physics.md §2): the intact set until d_max passes the crack, the damaged one after.
  const PlasticCurveSet law(virgin, fit.plasticity);
  std::optional<PlasticCurveSet> damaged_law;
  if (fit.damage.damaged_set)
    damaged_law.emplace(VirginCurve::from_curve(fit.damage.curve, SourceRef{}),
                        fit.damage.plasticity);
  const std::vector<double> d_max = running_max(d);
  fit.predicted_force.resize(m.size());
  std::vector<double> virgin_force(m.size());
  std::vector<std::size_t> virgin_idx;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const bool cracked = fit.damage.found && d_max[i] > fit.damage.crack_deformation;
    const PlasticCurveSet& set = cracked && damaged_law ? *damaged_law : law;
    fit.predicted_force[i] = map.force(set.force(d[i], d_max[i]));
    virgin_force[i] = map.force(set.virgin().force(d[i]));
  }
  // Per branch of the law: the virgin curve (every virgin point: its stretches between cycles
  // are short and nearly flat, too little signal for an R^2 of their own), then each
  // unloading and reloading branch in recording order.
  for (const Branch& b : fit.branches)
    if (b.kind == BranchKind::Virgin)
      for (std::size_t i = b.begin; i < b.end; ++i) virgin_idx.push_back(i);
  fit.branch_quality.push_back(
      {BranchKind::Virgin, fit_quality(fit.force, fit.predicted_force, virgin_idx)});
  for (const Branch& b : fit.branches) {
    if (b.kind == BranchKind::Virgin) continue;
    std::vector<std::size_t> idx;
    for (std::size_t i = b.begin; i < b.end; ++i) idx.push_back(i);
    fit.branch_quality.push_back({b.kind, fit_quality(fit.force, fit.predicted_force, idx)});
  }
  fit.virgin = fit_quality(fit.force, virgin_force, virgin_idx);
  fit.overall = fit_quality(fit.force, fit.predicted_force);
  return fit;
}

}  // namespace stemsim
