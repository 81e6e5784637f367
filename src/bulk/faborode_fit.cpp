#include "bulk/faborode_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/least_squares.hpp"

namespace stemsim {

double faborode_pressure(double K0, double b, double rho0, double rho) {
  // expm1 keeps P accurate for small b (rho - rho0), where P -> K0 (rho - rho0).
  return K0 / b * std::expm1(b * (rho - rho0));
}

namespace {

/// Slope of ln P vs rho over the upper half of the points with P > 0 (the exponential's rate
/// b), or 0 when it cannot be estimated.
double log_slope(const std::vector<double>& rho, const std::vector<double>& p) {
  double pmax = 0.0;
  for (double x : p) pmax = std::max(pmax, x);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    if (!(p[i] > 0.05 * pmax)) continue;
    const double y = std::log(p[i]);
    sx += rho[i];
    sy += y;
    sxx += rho[i] * rho[i];
    sxy += rho[i] * y;
    ++n;
  }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0.0 ? (n * sxy - sx * sy) / d : 0.0;
}

}  // namespace

FaborodeFit fit_faborode(const std::vector<double>& rho, const std::vector<double>& pressure) {
  FaborodeFit out;
  const std::size_t n = std::min(rho.size(), pressure.size());
  out.points = static_cast<int>(n);
  if (n < 4) return out;
  const auto [lo, hi] = std::minmax_element(rho.begin(), rho.begin() + static_cast<long>(n));
  double pmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) pmax = std::max(pmax, std::abs(pressure[i]));
  const double rho_lo = *lo, rho_hi = *hi;
  if (!(rho_hi > rho_lo) || !(pmax > 0.0)) return out;

  const ResidualFunction residuals = [&](const std::vector<double>& q, std::vector<double>& r) {
    for (std::size_t i = 0; i < n; ++i)
      r[i] = (faborode_pressure(q[0], q[1], q[2], rho[i]) - pressure[i]) / pmax;
    return true;
  };
  // Starts: rho0 a little below the first density, b from the slope of ln P, K0 so that the
  // curve passes through the densest point; several b (x 1/3, 1, 3) against a poor slope.
  const double span = rho_hi - rho_lo;
  const double b_slope = log_slope(rho, pressure);
  const double b_guess = b_slope > 0.0 ? b_slope : 3.0 / span;
  const double rho0_start = std::max(rho_lo - 0.05 * span, 0.5 * rho_lo);
  double best_sse = std::numeric_limits<double>::infinity();
  for (const double factor : {1.0, 1.0 / 3.0, 3.0}) {
    const double b0 = factor * b_guess;
    const double K0_start = b0 * pmax / std::expm1(b0 * (rho_hi - rho0_start));
    if (!(K0_start > 0.0) || !std::isfinite(K0_start)) continue;
    const std::vector<BoundedParameter> params{
        BoundedParameter::positive(K0_start), BoundedParameter::positive(b0),
        BoundedParameter::interval(0.0, rho_hi, rho0_start)};
    const LeastSquaresResult r = bounded_least_squares(residuals, params, static_cast<int>(n));
    if (r.sse < best_sse) {
      best_sse = r.sse;
      out.K0 = r.p[0];
      out.b = r.p[1];
      out.rho0 = r.p[2];
    }
  }
  if (!std::isfinite(best_sse)) return out;
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += pressure[i];
  mean /= static_cast<double>(n);
  double sse = 0.0, sst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = faborode_pressure(out.K0, out.b, out.rho0, rho[i]) - pressure[i];
    sse += e * e;
    sst += (pressure[i] - mean) * (pressure[i] - mean);
  }
  out.r2 = sst > 0.0 ? 1.0 - sse / sst : 0.0;
  out.rmse = std::sqrt(sse / static_cast<double>(n));
  out.ok = true;
  return out;
}

std::vector<std::size_t> loading_samples(const std::vector<double>& rho,
                                         const std::vector<double>& pressure,
                                         const std::vector<char>& loading, double onset) {
  std::vector<std::size_t> rising;
  double densest = -std::numeric_limits<double>::infinity();
  double pmax = 0.0;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    if (!loading[i] || !(rho[i] > densest)) continue;
    densest = rho[i];
    rising.push_back(i);
    pmax = std::max(pmax, pressure[i]);
  }
  std::vector<std::size_t> out;
  for (const std::size_t i : rising) {
    if (out.empty() && !(pressure[i] > onset * pmax)) continue;
    out.push_back(i);
  }
  return out;
}

}  // namespace stemsim
