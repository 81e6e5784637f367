#include "app/golden_curve.hpp"

#include <algorithm>
#include <cmath>

namespace stemsim {

bool strictly_monotone(const std::vector<double>& x) {
  if (x.size() < 2) return false;
  const bool up = x[1] > x[0];
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (up ? !(x[i] > x[i - 1]) : !(x[i] < x[i - 1])) return false;
  }
  return true;
}

CurveComparison compare_curve(const std::vector<double>& run_x, const std::vector<double>& run_y,
                              const std::vector<double>& ref_x, const std::vector<double>& ref_y) {
  CurveComparison c;
  for (double y : ref_y) c.peak = std::max(c.peak, std::abs(y));
  const double scale = c.peak > 0.0 ? c.peak : 1.0;
  // Work on an increasing copy of the run's x.
  std::vector<double> xs = run_x, ys = run_y;
  if (xs.size() >= 2 && xs.front() > xs.back()) {
    std::reverse(xs.begin(), xs.end());
    std::reverse(ys.begin(), ys.end());
  }
  double sum_sq = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < ref_x.size(); ++i) {
    const double x = ref_x[i];
    if (xs.empty() || x < xs.front() || x > xs.back()) {
      ++c.outside;
      continue;
    }
    const auto hi = std::lower_bound(xs.begin(), xs.end(), x);
    const std::size_t j = static_cast<std::size_t>(hi - xs.begin());
    double y = ys[j];
    if (j > 0 && xs[j] != x) {
      const double t = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
      y = ys[j - 1] + t * (ys[j] - ys[j - 1]);
    }
    const double e = y - ref_y[i];
    sum_sq += e * e;
    worst = std::max(worst, std::abs(e));
    ++c.compared;
  }
  c.rms = c.compared > 0 ? std::sqrt(sum_sq / c.compared) / scale : 0.0;
  c.max = worst / scale;
  return c;
}

}  // namespace stemsim
