#include "scenario/distribution_math.hpp"

#include <cmath>
#include <limits>

namespace stemsim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double standard_normal_pdf(double x) {
  return std::isinf(x) ? 0.0 : std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
}

double log_bound(double x) { return x > 0.0 ? std::log(x) : -kInf; }
}  // namespace

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

LognormalParams lognormal_params(double mean, double sd) {
  LognormalParams p;
  if (!(mean > 0.0)) return p;
  const double cv = sd / mean;
  const double sigma2 = std::log1p(cv * cv);
  p.sigma = std::sqrt(sigma2);
  p.mu = std::log(mean) - 0.5 * sigma2;
  return p;
}

double normal_mass(double mean, double sd, double lo, double hi) {
  if (sd == 0.0) return (mean >= lo && mean <= hi) ? 1.0 : 0.0;
  return standard_normal_cdf((hi - mean) / sd) - standard_normal_cdf((lo - mean) / sd);
}

double lognormal_mass(double mean, double sd, double lo, double hi) {
  if (sd == 0.0) return (mean >= lo && mean <= hi) ? 1.0 : 0.0;
  const LognormalParams p = lognormal_params(mean, sd);
  return standard_normal_cdf((log_bound(hi) - p.mu) / p.sigma) -
         standard_normal_cdf((log_bound(lo) - p.mu) / p.sigma);
}

double truncated_normal_mean(double mean, double sd, double lo, double hi) {
  if (sd == 0.0) return mean;
  const double a = (lo - mean) / sd, b = (hi - mean) / sd;
  const double mass = standard_normal_cdf(b) - standard_normal_cdf(a);
  if (!(mass > 0.0)) return mean;
  return mean + sd * (standard_normal_pdf(a) - standard_normal_pdf(b)) / mass;
}

double truncated_lognormal_mean(double mean, double sd, double lo, double hi) {
  if (sd == 0.0) return mean;
  const LognormalParams p = lognormal_params(mean, sd);
  const double a = (log_bound(lo) - p.mu) / p.sigma, b = (log_bound(hi) - p.mu) / p.sigma;
  const double mass = standard_normal_cdf(b) - standard_normal_cdf(a);
  if (!(mass > 0.0)) return mean;
  const double upper = standard_normal_cdf(b - p.sigma) - standard_normal_cdf(a - p.sigma);
  return std::exp(p.mu + 0.5 * p.sigma * p.sigma) * upper / mass;
}

}  // namespace stemsim
