#pragma once
// Bounded nonlinear least squares for `stemsim fit`: Eigen's Levenberg–Marquardt (MINPACK
// lmdif port, unsupported/Eigen/NonLinearOptimization) on minimise sum_i r_i(p)^2, with each
// parameter kept physical by a reparametrisation p = g(u) over an unbounded u:
//   positive     p = exp(u)                           (p > 0)
//   interval     p = lo + (hi - lo) / (1 + exp(-u))   (lo < p < hi)
// Uncertainties from the Jacobian at the optimum (Gauss–Newton linearisation):
//   Cov(u) = s^2 (J^T J)^-1,  s^2 = SSE / (n - m),  se(p_k) = |g_k'(u_k)| sqrt(Cov(u)_kk)
// (the delta method; J = dr/du by central differences).
#include <functional>
#include <string>
#include <vector>

namespace stemsim {

struct BoundedParameter {
  enum class Kind { Positive, Interval };
  Kind kind = Kind::Positive;
  double lo = 0.0, hi = 1.0;  // Interval bounds, in the parameter's unit
  double start = 1.0;         // strictly inside the bounds

  static BoundedParameter positive(double start) { return {Kind::Positive, 0.0, 0.0, start}; }
  static BoundedParameter interval(double lo, double hi, double start) {
    return {Kind::Interval, lo, hi, start};
  }
};

/// Residuals r_i (any unit, all the same) at physical parameters p; returns false where the
/// model cannot be evaluated (the step is rejected).
using ResidualFunction = std::function<bool(const std::vector<double>& p, std::vector<double>& r)>;

struct LeastSquaresResult {
  std::vector<double> p;               // physical parameters at the optimum
  std::vector<double> standard_error;  // same units; 0 when not determinable (n <= m, singular)
  double sse = 0.0;                    // sum of squared residuals
  int evaluations = 0;
  int status = 0;  // Eigen's LevenbergMarquardtSpace::Status
};

/// Minimises sum r_i^2 over `parameters` (m of them) with `residual_count` residuals.
LeastSquaresResult bounded_least_squares(const ResidualFunction& residuals,
                                         const std::vector<BoundedParameter>& parameters,
                                         int residual_count, int max_evaluations = 4000);

}  // namespace stemsim
