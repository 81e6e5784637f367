#include "fit/sample_statistics.hpp"

#include <cmath>

namespace stemsim {

void describe_column(ParameterColumn& c) {
  const double n = double(c.values.size());
  if (n == 0) return;
  double sum = 0.0;
  for (const double v : c.values) sum += v;
  c.mean = sum / n;
  double m2 = 0.0, m3 = 0.0;
  for (const double v : c.values) {
    m2 += (v - c.mean) * (v - c.mean);
    m3 += (v - c.mean) * (v - c.mean) * (v - c.mean);
  }
  c.sd = n > 1 ? std::sqrt(m2 / (n - 1)) : 0.0;
  // g1 = m3 / m2^(3/2) with population moments.
  c.skewness = n >= 3 && m2 > 0.0 ? (m3 / n) / std::pow(m2 / n, 1.5) : 0.0;
  bool positive = true;
  for (const double v : c.values) positive = positive && v > 0.0;
  c.lognormal = c.fitted && positive && c.sd > 0.0 && c.skewness > kLognormalSkewness;
}

std::vector<ParameterColumn> parameter_columns(const std::vector<ContactFit>& fits) {
  std::vector<ParameterColumn> cols{
      {"loading.curve.k_e", "k_e", "N/m^2", {}},
      {"loading.curve.f_y", "f_y", "N/m", {}},
      {"loading.curve.k_p", "k_p", "N/m^2", {}},
      {"loading.curve.d_touch", "d_touch", "m", {}},
      {"loading.curve.k_d", "k_d", "N/m^2", {}},
      {"plasticity.elastic_limit", "elastic_limit", "m", {}},
      {"plasticity.lambda_p", "lambda_p", "-", {}},
      {"plasticity.unload_exponent", "unload_exponent", "-", {}},
  };
  bool all_cracked = !fits.empty();
  for (const ContactFit& f : fits) {
    const double v[] = {f.curve.k_e,           f.curve.f_y,
                        f.curve.k_p,           f.curve.d_touch,
                        f.curve.k_d,           f.plasticity.elastic_limit,
                        f.plasticity.lambda_p, f.plasticity.unload_exponent};
    for (std::size_t k = 0; k < cols.size(); ++k) cols[k].values.push_back(v[k]);
    cols[3].fitted = cols[3].fitted && f.touch_fitted;
    cols[4].fitted = cols[4].fitted && f.touch_fitted;
    for (std::size_t k = 5; k < 8; ++k) cols[k].fitted = cols[k].fitted && f.plasticity_fitted;
    all_cracked = all_cracked && f.damage.found;
  }
  if (all_cracked) {
    ParameterColumn c{"damage.crack_deformation", "crack_deformation", "m", {}};
    for (const ContactFit& f : fits) c.values.push_back(f.damage.crack_deformation);
    cols.push_back(c);
  }
  for (ParameterColumn& c : cols) describe_column(c);
  return cols;
}

std::vector<std::vector<double>> correlation_matrix(const std::vector<ParameterColumn>& cols) {
  const std::size_t m = cols.size();
  std::vector<std::vector<double>> r(m, std::vector<double>(m, 0.0));
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b) {
      if (a == b) {
        r[a][b] = 1.0;
        continue;
      }
      double sab = 0.0, saa = 0.0, sbb = 0.0;
      for (std::size_t i = 0; i < cols[a].values.size(); ++i) {
        const double x = cols[a].values[i] - cols[a].mean, y = cols[b].values[i] - cols[b].mean;
        sab += x * y;
        saa += x * x;
        sbb += y * y;
      }
      r[a][b] = saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
    }
  return r;
}

std::vector<CorrelatedPair> correlated_pairs(const std::vector<ParameterColumn>& cols,
                                             const std::vector<std::vector<double>>& r) {
  std::vector<CorrelatedPair> out;
  for (std::size_t a = 0; a < cols.size(); ++a)
    for (std::size_t b = a + 1; b < cols.size(); ++b)
      if (cols[a].fitted && cols[b].fitted && std::abs(r[a][b]) > kStrongCorrelation)
        out.push_back({a, b, r[a][b]});
  return out;
}

}  // namespace stemsim
