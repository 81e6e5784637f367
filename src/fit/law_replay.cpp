#include "fit/law_replay.hpp"

#include <algorithm>

namespace stemsim {

std::vector<double> running_max(const std::vector<double>& d) {
  std::vector<double> m(d.size());
  double so_far = 0.0;  // m, an untouched stem
  for (std::size_t i = 0; i < d.size(); ++i) m[i] = so_far = std::max(so_far, d[i]);
  return m;
}

std::vector<double> replay_force_per_length(const PlasticCurveSet& law,
                                            const std::vector<double>& d) {
  const std::vector<double> d_max = running_max(d);
  std::vector<double> f(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) f[i] = law.force(d[i], d_max[i]);
  return f;
}

}  // namespace stemsim
