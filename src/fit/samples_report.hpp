#pragma once
// `stemsim fit a.csv b.csv ...`: the table of every sample's parameters, their correlations,
// the parameter file of the mean values and the file of their distributions.
//
// A contact parameter block holds numbers only (the scenario reader samples distributions for
// stem geometry, stems.<i>.length etc., not for contact laws, and the simulator has one law per
// material pair). So params.yaml holds the means, usable as is, and the distributions go to a
// file of the same layout with each parameter as {dist: normal|lognormal, mean, sd} (the
// scenario's distribution syntax), for sampling per stem once the reader takes it, or by hand.
#include <string>
#include <vector>

#include "fit/sample_statistics.hpp"

namespace stemsim {

/// Rows: every sample (by name), then mean, sd, the standard error of the mean sd / sqrt(n),
/// cv, skewness and the distribution chosen.
std::string samples_table_text(const std::vector<std::string>& names,
                               const std::vector<ParameterColumn>& columns);

/// The correlation matrix of the fitted parameters and the pairs with |r| > 0.7.
std::string correlation_text(const std::vector<ParameterColumn>& columns,
                             const std::vector<std::vector<double>>& r);

/// The contact block of the mean values, with the table, the correlations and every sample's
/// file as comments.
std::string mean_params_yaml(const std::vector<ContactFit>& fits,
                             const std::vector<std::string>& files,
                             const std::vector<ParameterColumn>& columns,
                             const std::string& comments);

/// The same layout with {dist: ..., mean, sd} per parameter (header comment: how to use it).
std::string distributions_yaml(const std::vector<std::string>& files,
                               const std::vector<ParameterColumn>& columns);

}  // namespace stemsim
