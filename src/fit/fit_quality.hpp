#pragma once
// Goodness of fit of predicted against measured values.
#include <cstddef>
#include <vector>

namespace stemsim {

struct FitQuality {
  double r2 = 0.0;    // coefficient of determination 1 - SS_res / SS_tot
  double rmse = 0.0;  // root mean square residual, in the unit of the values (N)
  std::size_t points = 0;
};

/// Over the indices `which` (all points when empty). SS_tot = 0 gives r2 = 1 if SS_res = 0,
/// else 0.
FitQuality fit_quality(const std::vector<double>& measured, const std::vector<double>& predicted,
                       const std::vector<std::size_t>& which = {});

}  // namespace stemsim
