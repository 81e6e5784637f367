#pragma once
// Golden-curve comparison (interface.md "Regression"): the run's curve y(x), linearly
// interpolated on the reference's x samples; errors relative to the reference's peak |y|.
#include <vector>

namespace stemsim {

struct CurveComparison {
  double rms = 0.0;         // sqrt(mean (y_run - y_ref)^2) / peak
  double max = 0.0;         // max |y_run - y_ref| / peak
  double peak = 0.0;        // max |y_ref|
  int compared = 0;         // reference samples inside the run's x range
  int outside = 0;          // reference samples outside it (a failure)
};

/// True if x is strictly increasing or strictly decreasing (at least two samples).
bool strictly_monotone(const std::vector<double>& x);

/// Compares; `run_x` must be strictly monotone (see strictly_monotone). A reference with a
/// zero peak uses 1 as its scale (absolute errors).
CurveComparison compare_curve(const std::vector<double>& run_x, const std::vector<double>& run_y,
                              const std::vector<double>& ref_x, const std::vector<double>& ref_y);

}  // namespace stemsim
