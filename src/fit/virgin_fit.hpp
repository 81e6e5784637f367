#pragma once
// Least-squares fit of the parametric virgin curve (physics.md §2; VirginCurve::from_curve) to
// per-contact virgin loading points (d_i m, f_i N/m). The curve is evaluated through
// VirginCurve::from_curve, so the fitted curve is exactly the one the simulator uses.
//   1. Initial guess: continuous piecewise-linear (hinge) least squares,
//        f = k_e min(d, d_y) + k_p clamp(d - d_y, 0, d_t - d_y) + k_d max(d - d_t, 0),
//      linear in the slopes for fixed corners; the corners are found on a grid.
//   2. Levenberg–Marquardt (least_squares.hpp) on the residuals relative to the largest force,
//      k_e, f_y, k_p, k_d > 0 and 0 < d_touch < D kept by reparametrisation; standard errors
//      from the Jacobian at the optimum.
// d_touch and k_d are fitted only when the data reach the touch corner; otherwise d_touch is
// (D - 2t)/2 (from --diameter/--wall) or twice the largest deformation measured, and
// k_d = VirginCurve::kDensificationRatio k_e, and a note says so.
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace stemsim {

struct VirginFitOptions {
  double outer_diameter = 0.0;  // m, 0 = unknown (no bound on d_touch)
  double wall_thickness = 0.0;  // m, 0 = unknown
};

struct VirginFit {
  CurveSpec curve;                 // per contact: N/m^2, N/m, m
  bool touch_fitted = false;       // d_touch and k_d come from the data
  CurveSpec standard_error;        // of each fitted field, same units; 0 = not fitted
  double rms = 0.0;                // N/m, root mean square residual
  std::vector<std::string> notes;  // what was assumed
};

/// Corner-line guess (step 1). `touch`: also look for a densification corner.
struct HingeGuess {
  CurveSpec curve;
  double sse = 0.0;  // (N/m)^2, sum of squared residuals
};
HingeGuess hinge_guess(const std::vector<double>& d, const std::vector<double>& f, bool touch);

/// Needs >= 5 points with some d > 0 and some f > 0 (throws std::invalid_argument otherwise).
VirginFit fit_virgin_curve(const std::vector<double>& d, const std::vector<double>& f,
                           const VirginFitOptions& options = {});

}  // namespace stemsim
