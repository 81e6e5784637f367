#include "fit/plasticity_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/plastic_curve_set.hpp"
#include "fit/law_replay.hpp"
#include "fit/least_squares.hpp"

namespace stemsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMinBranchPoints = 5;
constexpr double kMinExponent = 0.05, kMaxExponent = 50.0;  // bounds of n_u


}  // namespace

UnloadingShape fit_unloading_shape(const std::vector<double>& d, const std::vector<double>& f,
                                   const Branch& branch, double d_max, double f_max) {
  // Start: d_p where the force first drops below 2% of the peak, n = 1.5.
  double d_zero = -1.0;
  for (std::size_t i = branch.begin; i < branch.end; ++i)
    if (f[i] < 0.02 * f_max) {
      d_zero = d[i];
      break;
    }
  if (d_zero < 0.0) d_zero = 0.9 * d[branch.end - 1];
  const double s0 = std::clamp(d_zero / d_max, 0.01, 0.99);
  // Levenberg–Marquardt on r_i = (f_i - f_u(d_i)) / f_max, 0 < d_p < d_max, 0.05 < n < 50.
  const std::vector<BoundedParameter> params{
      BoundedParameter::interval(0.0, d_max, s0 * d_max),
      BoundedParameter::interval(kMinExponent, kMaxExponent, 1.5)};
  auto residuals = [&](const std::vector<double>& p, std::vector<double>& r) {
    const double gap = d_max - p[0];
    if (!(gap > 0.0)) return false;
    for (std::size_t i = branch.begin; i < branch.end; ++i) {
      const double ratio = std::clamp((d[i] - p[0]) / gap, 0.0, 1.0);
      r[i - branch.begin] = (f[i] - f_max * std::pow(ratio, p[1])) / f_max;
    }
    return true;
  };
  const LeastSquaresResult r =
      bounded_least_squares(residuals, params, static_cast<int>(branch.end - branch.begin));
  return UnloadingShape{r.p[0], r.p[1]};
}

PlasticityFit fit_plasticity(const VirginCurve& virgin, const CurveSpec& curve,
                             const std::vector<double>& d, const std::vector<double>& f,
                             const std::vector<Branch>& branches) {
  PlasticityFit fit;
  fit.plasticity.elastic_limit = 0.0;
  fit.plasticity.lambda_p = 0.0;
  fit.plasticity.unload_exponent = 1.0;
  fit.standard_error.unload_exponent = 0.0;  // not fitted until step 3

  // Step 1: each unloading branch from a new maximum.
  struct Pair {
    double d_max, d_p, exponent, weight;
  };
  std::vector<Pair> pairs;
  double last_max = -kInf;
  for (const Branch& b : branches) {
    if (b.kind != BranchKind::Unloading || b.end - b.begin < kMinBranchPoints) continue;
    if (!(b.history_max > last_max) || !(b.history_max > 0.0)) continue;
    last_max = b.history_max;
    const double f_max = virgin.force(b.history_max);
    if (!(f_max > 0.0)) continue;
    const UnloadingShape s = fit_unloading_shape(d, f, b, b.history_max, f_max);
    pairs.push_back({b.history_max, s.d_p, s.exponent, double(b.end - b.begin)});
  }
  fit.unloading_branches = static_cast<int>(pairs.size());
  if (pairs.empty()) {
    fit.notes.push_back(
        "no unloading branch in the data: plasticity kept at the reader's defaults "
        "(elastic_limit 0, lambda_p 0, unload_exponent 1: no residual deformation)");
    return fit;
  }

  // Step 2: d_p = lambda_p (d_max - d_y) through the pairs.
  const double yield = curve.f_y / curve.k_e;  // m, end of the elastic line
  double smallest = kInf, largest = 0.0, n_sum = 0.0, w_sum = 0.0;
  for (const Pair& p : pairs) {
    smallest = std::min(smallest, p.d_max);
    largest = std::max(largest, p.d_max);
    n_sum += p.weight * p.exponent;
    w_sum += p.weight;
  }
  double lambda = -1.0, d_y = -1.0;
  if (pairs.size() >= 2) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const Pair& p : pairs)
      sx += p.d_max, sy += p.d_p, sxx += p.d_max * p.d_max, sxy += p.d_max * p.d_p;
    const double n = double(pairs.size());
    const double det = n * sxx - sx * sx;
    if (det > 0.0) {
      const double slope = (n * sxy - sx * sy) / det, intercept = (sy - slope * sx) / n;
      if (slope > 0.0 && slope < 1.0 && -intercept / slope >= 0.0 && -intercept / slope < smallest)
        lambda = slope, d_y = -intercept / slope;
    }
  }
  if (lambda < 0.0) {  // one branch, or an inconsistent line: d_y from the virgin curve
    d_y = std::min(yield, 0.9 * smallest);
    double num = 0.0, den = 0.0;
    for (const Pair& p : pairs)
      num += p.d_p * (p.d_max - d_y), den += (p.d_max - d_y) * (p.d_max - d_y);
    lambda = std::clamp(den > 0.0 ? num / den : 0.0, 1e-3, 0.99);
    if (pairs.size() == 1)
      fit.notes.push_back("one unloading branch: elastic_limit set to f_y / k_e, not fitted");
  }
  const double n_u = std::clamp(n_sum / w_sum, 0.1, 20.0);

  // Step 3: refine on every unloading/reloading point with the simulator's law.
  std::vector<std::size_t> idx;
  for (const Branch& b : branches)
    if (b.kind != BranchKind::Virgin)
      for (std::size_t i = b.begin; i < b.end; ++i) idx.push_back(i);
  const std::vector<double> d_max = running_max(d);
  double f_scale = 0.0;
  for (const auto i : idx) f_scale = std::max(f_scale, std::abs(f[i]));
  f_scale = std::max(f_scale, 1e-300);
  // Levenberg–Marquardt (least_squares.hpp) on r_i = (f_i - f(d_i, d_max,i)) / f_scale:
  // 0 < d_y < the largest unloading d_max (an early branch may unload elastically),
  // 0 < lambda_p < 1, 0.05 < n_u < 50.
  const std::vector<BoundedParameter> params{
      BoundedParameter::interval(0.0, largest, std::clamp(d_y, 1e-3 * smallest, 0.99 * smallest)),
      BoundedParameter::interval(0.0, 1.0, std::clamp(lambda, 1e-3, 0.99)),
      BoundedParameter::interval(kMinExponent, kMaxExponent, std::clamp(n_u, 0.1, 20.0))};
  auto spec_of = [&](const std::vector<double>& p) {
    PlasticitySpec s;
    s.elastic_limit = p[0];
    s.lambda_p = p[1];
    s.unload_exponent = p[2];
    return s;
  };
  auto residuals = [&](const std::vector<double>& p, std::vector<double>& r) {
    const PlasticCurveSet law(virgin, spec_of(p));
    for (std::size_t k = 0; k < idx.size(); ++k)
      r[k] = (f[idx[k]] - law.force(d[idx[k]], d_max[idx[k]])) / f_scale;
    return true;
  };
  const LeastSquaresResult r =
      bounded_least_squares(residuals, params, static_cast<int>(idx.size()));
  fit.plasticity = spec_of(r.p);
  fit.standard_error = spec_of(r.standard_error);
  fit.rms = std::sqrt(r.sse / double(idx.size())) * f_scale;
  fit.fitted = true;
  return fit;
}

}  // namespace stemsim
