#include "fit/least_squares.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

namespace stemsim {

namespace {

/// p = g(u) and dp/du of one parameter (header: exp or scaled logistic).
double to_physical(const BoundedParameter& b, double u) {
  if (b.kind == BoundedParameter::Kind::Positive) return std::exp(u);
  // Strictly inside even where the logistic rounds to 0 or 1.
  const double margin = 1e-12 * (b.hi - b.lo);
  return std::clamp(b.lo + (b.hi - b.lo) / (1.0 + std::exp(-u)), b.lo + margin, b.hi - margin);
}
double derivative(const BoundedParameter& b, double u) {
  if (b.kind == BoundedParameter::Kind::Positive) return std::exp(u);
  const double s = 1.0 / (1.0 + std::exp(-u));
  return (b.hi - b.lo) * s * (1.0 - s);
}
double to_free(const BoundedParameter& b, double p) {
  if (b.kind == BoundedParameter::Kind::Positive) return std::log(p);
  const double s = (p - b.lo) / (b.hi - b.lo);
  return std::log(s / (1.0 - s));
}

/// A rejected evaluation: large residuals so that LM shrinks its step.
constexpr double kRejected = 1e20;

struct Functor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  Functor(const ResidualFunction& f, const std::vector<BoundedParameter>& b, int inputs, int values)
      : residuals(&f), parameters(&b), m(inputs), n(values) {}
  const ResidualFunction* residuals;
  const std::vector<BoundedParameter>* parameters;
  int m, n;
  mutable int evaluations = 0;
  mutable std::vector<double> p, r;

  int inputs() const { return m; }
  int values() const { return n; }
  int operator()(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
    ++evaluations;
    p.resize(std::size_t(m));
    bool ok = true;
    for (int k = 0; k < m; ++k) {
      p[std::size_t(k)] = to_physical((*parameters)[std::size_t(k)], u[k]);
      ok = ok && std::isfinite(p[std::size_t(k)]);
    }
    r.assign(std::size_t(n), 0.0);
    ok = ok && (*residuals)(p, r) && r.size() == std::size_t(n);
    for (int i = 0; i < n; ++i)
      out[i] = ok && std::isfinite(r[std::size_t(i)]) ? r[std::size_t(i)] : kRejected;
    return 0;
  }
};

}  // namespace

LeastSquaresResult bounded_least_squares(const ResidualFunction& residuals,
                                         const std::vector<BoundedParameter>& parameters,
                                         int residual_count, int max_evaluations) {
  const int m = static_cast<int>(parameters.size());
  const int n = residual_count;
  Functor f(residuals, parameters, m, n);
  Eigen::VectorXd u(m);
  for (int k = 0; k < m; ++k)
    u[k] = to_free(parameters[std::size_t(k)], parameters[std::size_t(k)].start);

  LeastSquaresResult out;
  if (n >= m && m > 0) {
    Eigen::NumericalDiff<Functor, Eigen::Central> diff(f);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Functor, Eigen::Central>> lm(diff);
    lm.parameters.maxfev = max_evaluations;
    lm.parameters.xtol = 1e-12;
    lm.parameters.ftol = 1e-14;
    out.status = static_cast<int>(lm.minimize(u));
  }
  Eigen::VectorXd r(n);
  f(u, r);
  out.sse = r.squaredNorm();
  out.evaluations = f.evaluations;
  out.p.resize(std::size_t(m));
  for (int k = 0; k < m; ++k) out.p[std::size_t(k)] = to_physical(parameters[std::size_t(k)], u[k]);

  // Standard errors (header): central-difference Jacobian in u at the optimum.
  out.standard_error.assign(std::size_t(m), 0.0);
  if (n <= m) return out;
  Eigen::MatrixXd J(n, m);
  Eigen::VectorXd rp(n), rm(n);
  for (int k = 0; k < m; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(u[k]));
    Eigen::VectorXd up = u, um = u;
    up[k] += h;
    um[k] -= h;
    f(up, rp);
    f(um, rm);
    J.col(k) = (rp - rm) / (2.0 * h);
  }
  if (!J.allFinite() || (r.array().abs() >= kRejected).any()) return out;
  const double s2 = out.sse / double(n - m);
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(JtJ);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return out;
  const Eigen::MatrixXd cov = s2 * ldlt.solve(Eigen::MatrixXd::Identity(m, m));
  for (int k = 0; k < m; ++k)
    if (cov(k, k) > 0.0 && std::isfinite(cov(k, k)))
      out.standard_error[std::size_t(k)] =
          std::abs(derivative(parameters[std::size_t(k)], u[k])) * std::sqrt(cov(k, k));
  return out;
}

}  // namespace stemsim
