#include "fit/fit_quality.hpp"

#include <cmath>

namespace stemsim {

FitQuality fit_quality(const std::vector<double>& measured, const std::vector<double>& predicted,
                       const std::vector<std::size_t>& which) {
  std::vector<std::size_t> all;
  const std::vector<std::size_t>* idx = &which;
  if (which.empty()) {
    all.resize(measured.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    idx = &all;
  }
  FitQuality q;
  q.points = idx->size();
  if (q.points == 0) return q;
  double mean = 0.0;
  for (const auto i : *idx) mean += measured[i];
  mean /= double(q.points);
  double ss_res = 0.0, ss_tot = 0.0;
  for (const auto i : *idx) {
    ss_res += (measured[i] - predicted[i]) * (measured[i] - predicted[i]);
    ss_tot += (measured[i] - mean) * (measured[i] - mean);
  }
  q.rmse = std::sqrt(ss_res / double(q.points));
  q.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : (ss_res == 0.0 ? 1.0 : 0.0);
  return q;
}

}  // namespace stemsim
