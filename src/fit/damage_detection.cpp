#include "fit/damage_detection.hpp"

#include <algorithm>
#include <cmath>

namespace stemsim {

namespace {

constexpr double kNoiseMultiple = 8.0;  // a fall must exceed 8 sigma of the noise

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

std::optional<ForceDrop> find_force_drop(const std::vector<double>& x,
                                         const std::vector<double>& force,
                                         const std::vector<Branch>& branches,
                                         const DropOptions& o) {
  std::vector<std::size_t> v;  // virgin points in recording order
  for (const Branch& b : branches)
    if (b.kind == BranchKind::Virgin)
      for (std::size_t i = b.begin; i < b.end; ++i) v.push_back(i);
  const std::size_t m = std::max<std::size_t>(o.points, 1);
  if (v.size() < 2 * m + 1) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double window = o.window * (*hi - *lo);
  double f_max = 0.0;
  for (const std::size_t i : v) f_max = std::max(f_max, force[i]);
  // Noise level sigma from the second differences of the virgin forces (white noise:
  // sd = sqrt(6) sigma; the smooth curve hardly contributes), robustly: 1.4826 MAD.
  std::vector<double> d2;
  for (std::size_t k = 1; k + 1 < v.size(); ++k)
    d2.push_back(force[v[k + 1]] - 2.0 * force[v[k]] + force[v[k - 1]]);
  const double mid = median(d2);
  for (double& e : d2) e = std::abs(e - mid);
  const double sigma = 1.4826 * median(d2) / std::sqrt(6.0);
  std::vector<double> before(m), after(m);
  for (std::size_t k = m - 1; k + m < v.size(); ++k) {
    if (x[v[k + m]] - x[v[k + 1 - m]] > window) continue;  // not sudden
    for (std::size_t j = 0; j < m; ++j) {
      before[j] = force[v[k + 1 - m + j]];
      after[j] = force[v[k + 1 + j]];
    }
    const double f_before = median(before), f_after = median(after);
    if (!(f_before >= o.floor * f_max) ||
        !(f_before - f_after > std::max(o.drop * f_before, kNoiseMultiple * sigma)))
      continue;
    ForceDrop drop;
    drop.peak = v[k + 1 - m];
    for (std::size_t j = k + 1 - m; j <= k + m; ++j)
      if (force[v[j]] > force[drop.peak]) drop.peak = v[j];
    drop.bottom = drop.peak;
    for (std::size_t j = k + 1 - m; j <= k + m; ++j)
      if (v[j] > drop.peak && force[v[j]] < force[drop.bottom]) drop.bottom = v[j];
    drop.relative_drop = (force[drop.peak] - force[drop.bottom]) / force[drop.peak];
    return drop;
  }
  return std::nullopt;
}

}  // namespace stemsim
