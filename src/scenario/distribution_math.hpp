#pragma once
// Closed forms for (truncated) normal and lognormal distributions, used for nominal values and
// to check that truncation bounds keep enough of the distribution to sample by rejection.
namespace stemsim {

/// Standard normal CDF Phi(x) = erfc(-x / sqrt 2) / 2 (x may be +-inf).
double standard_normal_cdf(double x);

/// Lognormal of a variable with mean m and standard deviation s:
/// sigma^2 = ln(1 + s^2/m^2), mu = ln m - sigma^2 / 2.
struct LognormalParams {
  double mu = 0.0, sigma = 0.0;
};
LognormalParams lognormal_params(double mean, double sd);

/// Probability mass in [lo, hi] (bounds may be +-inf).
double normal_mass(double mean, double sd, double lo, double hi);
double lognormal_mass(double mean, double sd, double lo, double hi);

/// Mean of the distribution restricted to [lo, hi]:
/// normal: mean + sd (phi(a) - phi(b)) / (Phi(b) - Phi(a)), a, b the standardised bounds;
/// lognormal: e^(mu + sigma^2/2) [Phi(B - sigma) - Phi(A - sigma)] / [Phi(B) - Phi(A)],
/// A, B = (ln bound - mu) / sigma.
double truncated_normal_mean(double mean, double sd, double lo, double hi);
double truncated_lognormal_mean(double mean, double sd, double lo, double hi);

}  // namespace stemsim
