#pragma once
// Several samples of one material (biological variation): the fitted parameters of each, their
// mean, standard deviation (n - 1), skewness and correlations, and the distribution a scenario
// would sample them from (scenario.hpp Distribution: normal, or lognormal where every value is
// positive and the sample is right-skewed).
#include <string>
#include <vector>

#include "fit/contact_fit.hpp"

namespace stemsim {

struct ParameterColumn {
  std::string key;             // dotted key in the contact block: "loading.curve.k_e"
  std::string name;            // "k_e"
  std::string unit;            // "N/m^2"
  std::vector<double> values;  // one per sample
  bool fitted = true;          // fitted in every sample (false: a default somewhere)
  double mean = 0.0, sd = 0.0, skewness = 0.0;  // sd with n - 1; skewness g1 (0 for n < 3)
  bool lognormal = false;                       // all > 0 and skewness > kLognormalSkewness
};

inline constexpr double kLognormalSkewness = 0.5;
inline constexpr double kStrongCorrelation = 0.7;

/// Fills mean, sd, skewness and lognormal from `values` and `fitted`.
void describe_column(ParameterColumn& column);

/// The parameters of the plastic law (curve, plasticity, crack deformation where every sample
/// found one) across `fits`, with their statistics.
std::vector<ParameterColumn> parameter_columns(const std::vector<ContactFit>& fits);

/// Pearson correlation of every pair of columns (1 on the diagonal; 0 where a column does not
/// vary).
std::vector<std::vector<double>> correlation_matrix(const std::vector<ParameterColumn>& columns);

struct CorrelatedPair {
  std::size_t a = 0, b = 0;  // column indices
  double r = 0.0;
};
/// Pairs of fitted columns with |r| > kStrongCorrelation.
std::vector<CorrelatedPair> correlated_pairs(const std::vector<ParameterColumn>& columns,
                                             const std::vector<std::vector<double>>& r);

}  // namespace stemsim
