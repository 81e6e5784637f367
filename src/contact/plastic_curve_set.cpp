#include "contact/plastic_curve_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "contact/input_blame.hpp"

namespace stemsim {

PlasticCurveSet::PlasticCurveSet(VirginCurve virgin, const PlasticitySpec& p,
                                 const SourceRef& fallback)
    : virgin_(std::move(virgin)) {
  const SourceRef& where = p.source.file.empty() && p.source.key.empty() ? fallback : p.source;
  if (!(p.elastic_limit >= 0.0) || !std::isfinite(p.elastic_limit))
    refuse(where, "elastic_limit", "a deformation >= 0 (m)", number_text(p.elastic_limit));
  if (!(p.lambda_p >= 0.0 && p.lambda_p < 1.0))
    refuse(where, "lambda_p", "a value in [0, 1)", number_text(p.lambda_p));
  if (!(p.unload_exponent > 0.0) || !std::isfinite(p.unload_exponent))
    refuse(where, "unload_exponent", "a value > 0", number_text(p.unload_exponent));
  elastic_limit_ = p.elastic_limit;
  lambda_p_ = p.lambda_p;
  n_u_ = p.unload_exponent;

  if (p.table_d_max.empty() && p.table_d_p.empty()) return;
  const auto& xm = p.table_d_max;
  const auto& xp = p.table_d_p;
  if (xm.size() != xp.size())
    refuse(where, "table_d_p", "as many values as table_d_max (" + std::to_string(xm.size()) + ")",
           std::to_string(xp.size()));
  if (xm.size() < 2) refuse(where, "table_d_max", "at least 2 points", std::to_string(xm.size()));
  for (std::size_t i = 0; i < xm.size(); ++i) {
    if (!std::isfinite(xm[i]) || xm[i] < 0.0 || (i > 0 && !(xm[i] > xm[i - 1])))
      refuse(where, "table_d_max", "strictly increasing deformations >= 0 (m)",
             number_text(xm[i]) + (i > 0 ? " after " + number_text(xm[i - 1]) : ""));
    if (!std::isfinite(xp[i]) || xp[i] < 0.0 || (i > 0 && xp[i] < xp[i - 1]))
      refuse(where, "table_d_p", "non-decreasing residual deformations >= 0 (m)",
             number_text(xp[i]) + (i > 0 ? " after " + number_text(xp[i - 1]) : ""));
    if (xp[i] > 0.0 && !(xp[i] < xm[i]))
      refuse(where, "table_d_p", "d_p < d_max at every point (d_max = " + number_text(xm[i]) + ")",
             number_text(xp[i]));
  }
  std::vector<double> x, y;
  const double start = std::min(elastic_limit_, xm.front());
  const bool prepend = xm.front() > start && xp.front() > 0.0;
  if (prepend) {  // 0 up to d_y, then a straight line to the first point
    x.push_back(start);
    y.push_back(0.0);
  }
  x.insert(x.end(), xm.begin(), xm.end());
  y.insert(y.end(), xp.begin(), xp.end());
  residual_table_ = PiecewiseCubic::pchip(x, y, prepend);
  table_end_slope_ = std::clamp(residual_table_->end_slope(), 0.0, 1.0);
}

double PlasticCurveSet::rule_residual(double d_max) const {
  double d_p = 0.0;
  if (residual_table_) {
    const PiecewiseCubic& t = *residual_table_;
    if (d_max <= t.first_x()) return 0.0;
    d_p = d_max >= t.last_x() ? t.end_value() + table_end_slope_ * (d_max - t.last_x())
                              : t.value(d_max);
  } else {
    if (d_max <= elastic_limit_) return 0.0;
    d_p = lambda_p_ * (d_max - elastic_limit_);
  }
  return std::clamp(d_p, 0.0, std::max(d_max, 0.0));
}

double PlasticCurveSet::residual(double d_max) const {
  const double d_p = rule_residual(d_max);
  if (!(d_max > floor_onset_)) return d_p;
  // W(d_max) = max(W_rule(d_max), running maximum of the samples below it); then the branch
  // stores S = E_v - W = f_v (d_max - d_p) / (n_u + 1), so d_p = d_max - (n_u + 1) S / f_v.
  const double f = virgin_.force(d_max), e = virgin_.energy(d_max);
  if (!(f > 0.0)) return d_p;
  const double w_rule = e - f * (d_max - d_p) / (n_u_ + 1.0);
  const auto i = std::min(work_floor_.size() - 1, static_cast<std::size_t>(d_max / floor_step_));
  const double w = std::max(w_rule, work_floor_[i]);
  if (w <= w_rule) return d_p;
  const double gap = (n_u_ + 1.0) * std::max(0.0, e - w) / f;
  return std::clamp(d_max - gap, d_p, d_max);
}

void PlasticCurveSet::keep_dissipative(double d_limit) {
  if (residual_table_ || !(d_limit > 0.0)) return;
  constexpr int kSamples = 4000;
  work_floor_.assign(kSamples + 1, 0.0);
  floor_step_ = d_limit / kSamples;
  double running = 0.0;
  for (int i = 1; i <= kSamples; ++i) {
    const double d = i * floor_step_;
    const double w = d <= elastic_limit_ ? 0.0  // elastic: nothing dissipated
                                         : virgin_.energy(d) - virgin_.force(d) * (d - rule_residual(d)) / (n_u_ + 1.0);
    if (w < running && !std::isfinite(floor_onset_)) floor_onset_ = (i - 1) * floor_step_;
    running = std::max(running, w);
    work_floor_[i] = running;
  }
  if (!std::isfinite(floor_onset_)) work_floor_.clear();
}

double PlasticCurveSet::slope(double d, double d_max) const {
  if (d >= d_max) return virgin_.slope(d);
  const double d_p = residual(d_max), gap = d_max - d_p;
  if (elastic(d_max, gap)) return virgin_.slope(d);
  if (d <= d_p) return 0.0;
  const double ratio = (d - d_p) / gap;
  // d/dd [f_v(d_max) ratio^n_u] = f_v(d_max) n_u ratio^(n_u - 1) / gap
  return virgin_.force(d_max) * n_u_ * std::pow(ratio, n_u_ - 1.0) / gap;
}

double PlasticCurveSet::stored_energy(double d, double d_max) const {
  if (d >= d_max) d_max = d;  // on the virgin curve
  if (d <= 0.0) return 0.0;
  const double d_p = residual(d_max), gap = d_max - d_p;
  if (elastic(d_max, gap)) return virgin_.energy(d);
  if (d <= d_p) return 0.0;
  // integral_{d_p}^{d} f_v(d_max) ((x - d_p)/gap)^n_u dx
  //   = f_v(d_max) gap / (n_u + 1) ((d - d_p)/gap)^(n_u + 1)
  const double ratio = (d - d_p) / gap;
  return virgin_.force(d_max) * gap / (n_u_ + 1.0) * ratio * power(ratio);
}

PlasticCurveSet::State PlasticCurveSet::evaluate(double d, double d_max) const {
  if (d <= 0.0) {  // no deformation: no energy; the force and slope of the curve at 0
    if (d < 0.0) return {};
    return {force(0.0, d_max), slope(0.0, d_max), 0.0};
  }
  if (d < d_max) return evaluate(d, branch(d_max));
  // On the virgin curve (d_max = d): its force and slope; the energy the branch from here
  // would return.
  const double d_p = residual(d), gap = d - d_p;
  const PiecewiseCubic::Sample v = virgin_.sample(d);
  if (elastic(d, gap)) return {v.value, v.slope, v.integral};  // never past the elastic limit
  return {v.value, v.slope, v.value * gap / (n_u_ + 1.0)};
}

PlasticCurveSet::State PlasticCurveSet::evaluate(double d, const Branch& b) const {
  if (d <= 0.0 || d >= b.d_max) return evaluate(d, b.d_max);
  if (b.gap <= kTinyGap) {  // never loaded past the elastic limit: the virgin curve itself
    const PiecewiseCubic::Sample v = virgin_.sample(d);
    return {v.value, v.slope, v.integral};
  }
  if (d <= b.d_p) return {};
  // f_u = f_max ratio^n_u, its slope, and
  // integral_{d_p}^{d} f_u dx = f_max gap / (n_u + 1) ratio^(n_u + 1), ratio = (d - d_p) / gap.
  const double ratio = (d - b.d_p) / b.gap;
  const double ratio_n1 = power_minus_one(ratio);  // ratio^(n_u - 1)
  return {b.f_max * ratio_n1 * ratio, b.f_max * n_u_ * ratio_n1 / b.gap,
          b.f_max * b.gap / (n_u_ + 1.0) * ratio_n1 * ratio * ratio};
}

double PlasticCurveSet::branch_root_slope(const Branch& b) const {
  const double root = n_u_ == 1.0 ? b.f_max : n_u_ == 2.0 ? std::sqrt(b.f_max) : std::pow(b.f_max, 1.0 / n_u_);
  return root / b.gap;
}

double PlasticCurveSet::energy_release_onset(double d_limit) const {
  constexpr int kSamples = 2000;
  double previous = 0.0;
  for (int i = 1; i <= kSamples; ++i) {
    const double d_max = d_limit * i / kSamples;
    const double w = plastic_work(d_max);
    const double tolerance = 1e-12 * virgin_.energy(d_max);
    if (w < -tolerance || w < previous - tolerance) return d_max;
    previous = w;
  }
  return std::numeric_limits<double>::infinity();
}

double PlasticCurveSet::max_slope(double d_limit) const {
  double best = virgin_.max_slope(d_limit);
  if (d_limit <= 0.0) return best;
  auto unload_slope = [&](double d_max) {
    const double gap = d_max - residual(d_max);
    if (elastic(d_max, gap)) return 0.0;
    return virgin_.force(d_max) * std::max(n_u_, 1.0) / gap;
  };
  constexpr int kSamples = 200;
  for (int i = 1; i <= kSamples; ++i) best = std::max(best, unload_slope(d_limit * i / kSamples));
  for (const auto& piece : virgin_.shape().pieces())
    if (piece.x0 > 0.0 && piece.x0 <= d_limit) best = std::max(best, unload_slope(piece.x0));
  return best;
}

}  // namespace stemsim
