#pragma once
// Fitting the plastic part of the law (physics.md §2) to unloading/reloading branches, given
// the fitted virgin curve:
//   d_p = lambda_p (d_max - d_y)   (0 while d_max <= d_y = elastic_limit)
//   f_u(d) = f_v(d_max) ((d - d_p) / (d_max - d_p))^n_u.
// 1. Each unloading branch from a new maximum d_max gives (d_p, n) by a two-parameter least
//    squares (Levenberg–Marquardt) of f_u with f_v(d_max) from the virgin curve (d_p: where
//    the force returns to ~0).
// 2. A straight line through the (d_max, d_p) pairs gives lambda_p (slope) and d_y (where it
//    crosses d_p = 0); one branch alone: d_y = f_y / k_e. n_u = point-weighted mean of n.
// 3. Levenberg–Marquardt (least_squares.hpp) on all unloading and reloading points, replaying
//    the history through PlasticCurveSet (exactly the simulator's law), refines
//    (d_y, lambda_p, n_u); standard errors from the Jacobian at the optimum.
#include <string>
#include <vector>

#include "contact/virgin_curve.hpp"
#include "fit/branches.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

struct PlasticityFit {
  PlasticitySpec plasticity;   // elastic_limit (m), lambda_p, unload_exponent
  PlasticitySpec standard_error;  // of elastic_limit, lambda_p, unload_exponent (step 3)
  bool fitted = false;         // false: no usable unloading branch, defaults kept
  int unloading_branches = 0;  // branches used in step 1
  double rms = 0.0;            // N/m over unloading + reloading points (step 3)
  std::vector<std::string> notes;
};

/// Unloading branch shape (step 1): residual deformation d_p (m) and exponent n.
struct UnloadingShape {
  double d_p = 0.0;
  double exponent = 1.0;
};
UnloadingShape fit_unloading_shape(const std::vector<double>& d, const std::vector<double>& f,
                                   const Branch& branch, double d_max, double f_max);

/// d, f: per-contact points in recording order (m, N/m); branches from split_branches(d).
/// Branches with fewer than 5 points are not used.
PlasticityFit fit_plasticity(const VirginCurve& virgin, const CurveSpec& curve,
                             const std::vector<double>& d, const std::vector<double>& f,
                             const std::vector<Branch>& branches);

}  // namespace stemsim
