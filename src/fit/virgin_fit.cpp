#include "fit/virgin_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "contact/virgin_curve.hpp"
#include "fit/least_squares.hpp"

namespace stemsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Least squares of f on the hinge basis for corners d_y < d_t (d_t = inf: two lines).
/// Returns the slopes (k_e, k_p, k_d) and the SSE; SSE = inf when k_e <= 0. Plain doubles:
/// this runs a few thousand times per fit (normal equations, Gaussian elimination).
struct HingeSolution {
  double k_e = 0.0, k_p = 0.0, k_d = 0.0, sse = kInf;
};
HingeSolution solve_hinge(const std::vector<double>& d, const std::vector<double>& f, double d_y,
                          double d_t) {
  const int m = std::isfinite(d_t) ? 3 : 2;
  double a[3][3] = {}, b[3] = {}, ff = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double phi[3] = {std::min(d[i], d_y), std::clamp(d[i] - d_y, 0.0, d_t - d_y),
                           m == 3 ? std::max(d[i] - d_t, 0.0) : 0.0};
    for (int r = 0; r < m; ++r) {
      b[r] += phi[r] * f[i];
      for (int c = r; c < m; ++c) a[r][c] += phi[r] * phi[c];
    }
    ff += f[i] * f[i];
  }
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < r; ++c) a[r][c] = a[c][r];
  double lu[3][3], k[3];
  for (int r = 0; r < m; ++r) {
    k[r] = b[r];
    for (int c = 0; c < m; ++c) lu[r][c] = a[r][c];
  }
  for (int p = 0; p < m; ++p) {  // symmetric positive semi-definite: no pivoting needed
    if (!(lu[p][p] > 1e-300)) return HingeSolution{};
    for (int r = p + 1; r < m; ++r) {
      const double q = lu[r][p] / lu[p][p];
      for (int c = p; c < m; ++c) lu[r][c] -= q * lu[p][c];
      k[r] -= q * k[p];
    }
  }
  for (int r = m - 1; r >= 0; --r) {
    for (int c = r + 1; c < m; ++c) k[r] -= lu[r][c] * k[c];
    k[r] /= lu[r][r];
  }
  HingeSolution s;
  s.k_e = k[0];
  s.k_p = k[1];
  s.k_d = m == 3 ? k[2] : 0.0;
  if (!(s.k_e > 0.0)) return s;
  // SSE = f.f - 2 k.b + k.A.k
  double sse = ff;
  for (int r = 0; r < m; ++r) {
    sse -= 2.0 * k[r] * b[r];
    for (int c = 0; c < m; ++c) sse += k[r] * a[r][c] * k[c];
  }
  s.sse = std::max(sse, 0.0);
  return s;
}

}  // namespace

HingeGuess hinge_guess(const std::vector<double>& d, const std::vector<double>& f, bool touch) {
  const double d_end = *std::max_element(d.begin(), d.end());
  constexpr int kCorners = 60;
  HingeSolution best;
  double best_y = 0.0, best_t = kInf;
  auto consider = [&](double d_y, double d_t) {
    const HingeSolution s = solve_hinge(d, f, d_y, d_t);
    if (s.sse < best.sse) best = s, best_y = d_y, best_t = d_t;
  };
  for (int i = 1; i <= kCorners; ++i) {
    const double d_y = d_end * 0.97 * i / kCorners;
    if (!touch) {
      consider(d_y, kInf);
      continue;
    }
    for (int j = 1; j <= kCorners / 2; ++j) {
      const double d_t = d_y + (0.97 * d_end - d_y) * j / (kCorners / 2 + 1);
      if (d_t > d_y) consider(d_y, d_t);
    }
  }
  // Finer search around the best corner(s).
  const double step = d_end * 0.97 / kCorners;
  const double y0 = best_y, t0 = best_t;
  for (int i = -10; i <= 10; ++i) {
    const double d_y = y0 + 0.1 * step * i;
    if (d_y <= 0.0) continue;
    if (!std::isfinite(t0)) {
      consider(d_y, kInf);
      continue;
    }
    for (int j = -10; j <= 10; ++j) {
      const double d_t = t0 + 0.1 * step * j;
      if (d_t > d_y) consider(d_y, d_t);
    }
  }
  HingeGuess g;
  g.sse = best.sse;
  g.curve.k_e = best.k_e;
  g.curve.f_y = best.k_e * best_y;
  g.curve.k_p = best.k_p;
  g.curve.d_touch = std::isfinite(best_t) ? best_t : 0.0;
  g.curve.k_d = best.k_d;
  return g;
}

VirginFit fit_virgin_curve(const std::vector<double>& d, const std::vector<double>& f,
                           const VirginFitOptions& options) {
  if (d.size() != f.size() || d.size() < 5)
    throw std::invalid_argument("fit_virgin_curve: needs >= 5 (d, f) points");
  const double d_end = *std::max_element(d.begin(), d.end());  // m
  const double f_end = *std::max_element(f.begin(), f.end());  // N/m
  if (!(d_end > 0.0) || !(f_end > 0.0))
    throw std::invalid_argument("fit_virgin_curve: no point with d > 0 and f > 0");
  const double D = options.outer_diameter, t = options.wall_thickness;
  const bool have_section = D > 0.0 && t > 0.0 && t <= 0.5 * D;

  VirginFit fit;
  const HingeGuess two = hinge_guess(d, f, false);
  const HingeGuess three = hinge_guess(d, f, true);
  CurveSpec c = two.curve;
  const std::size_t beyond = static_cast<std::size_t>(
      std::count_if(d.begin(), d.end(), [&](double x) { return x > three.curve.d_touch; }));
  const bool densifies = three.curve.d_touch > 0.0 && three.sse < 0.5 * two.sse &&
                         three.curve.k_d > 0.05 * three.curve.k_e &&
                         three.curve.k_d > 3.0 * std::max(three.curve.k_p, 0.0) && beyond >= 5;
  if (densifies) c = three.curve;
  c.k_p = std::max(c.k_p, 1e-3 * c.k_e);  // the law needs k_p >= 0; start inside
  if (c.f_y >= 0.9 * c.k_e * d_end)
    fit.notes.push_back("the data barely pass the elastic range: f_y is uncertain");

  if (!densifies) {
    c.d_touch = have_section ? 0.5 * (D - 2.0 * t) : 2.0 * d_end;
    c.k_d = VirginCurve::kDensificationRatio * c.k_e;
  }
  if (D > 0.0 && c.d_touch >= D) c.d_touch = 0.95 * D;
  // Touch corner reached when the data enter its blend [d_touch - w_t, ...] (virgin_curve.hpp).
  const double d_y = c.f_y / c.k_e;
  const bool touch_free = densifies || d_end > c.d_touch - 0.2 * (c.d_touch - d_y);

  // Step 2: Levenberg–Marquardt on r_i = (f_i - f_v(d_i)) / f_end, parameters kept physical
  // (least_squares.hpp): k_e, f_y, k_p, k_d > 0; 0 < d_touch < D when D is known.
  std::vector<BoundedParameter> params{BoundedParameter::positive(c.k_e),
                                       BoundedParameter::positive(c.f_y),
                                       BoundedParameter::positive(c.k_p)};
  if (touch_free) {
    params.push_back(D > 0.0 ? BoundedParameter::interval(0.0, D, std::min(c.d_touch, 0.95 * D))
                             : BoundedParameter::positive(c.d_touch));
    params.push_back(BoundedParameter::positive(std::max(c.k_d, 1e-3 * c.k_e)));
  }
  auto curve_of = [&](const std::vector<double>& p) {
    CurveSpec s = c;
    s.k_e = p[0];
    s.f_y = p[1];
    s.k_p = p[2];
    if (touch_free) {
      s.d_touch = p[3];
      s.k_d = p[4];
    }
    return s;
  };
  auto residuals = [&](const std::vector<double>& p, std::vector<double>& r) {
    const CurveSpec s = curve_of(p);
    if (!(s.d_touch > 0.0) || !(s.f_y > 0.0) || !(s.k_e > 0.0)) return false;
    const VirginCurve curve = VirginCurve::from_curve(s, SourceRef{});
    for (std::size_t i = 0; i < d.size(); ++i) r[i] = (f[i] - curve.force(d[i])) / f_end;
    return true;
  };
  const LeastSquaresResult r =
      bounded_least_squares(residuals, params, static_cast<int>(d.size()));
  fit.curve = curve_of(r.p);
  const std::vector<double>& se = r.standard_error;
  fit.standard_error = CurveSpec{se[0], se[1], se[2], touch_free ? se[3] : 0.0,
                                 touch_free ? se[4] : 0.0};
  fit.touch_fitted = touch_free;
  fit.rms = std::sqrt(r.sse / double(d.size())) * f_end;
  if (!touch_free)
    fit.notes.push_back(fmt::format(
        "the data do not reach wall contact: d_touch = {} and k_d = {} k_e are {}, not fitted",
        have_section ? "(D - 2t)/2" : "2 x the largest deformation measured",
        VirginCurve::kDensificationRatio,
        have_section ? "from --diameter/--wall" : "placeholders (give --diameter/--wall)"));
  return fit;
}

}  // namespace stemsim
