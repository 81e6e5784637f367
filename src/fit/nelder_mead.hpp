#pragma once
// Derivative-free minimisation (Nelder & Mead 1965, with the standard coefficients
// reflection 1, expansion 2, contraction 1/2, shrink 1/2, as in Lagarias et al. 1998), restarted
// from the best point until a restart no longer improves. Cost functions may return +infinity
// for points outside the allowed region.
#include <functional>
#include <vector>

namespace stemsim {

struct NelderMeadOptions {
  double initial_step = 0.1;   // simplex edge along each coordinate (same units as x)
  double tolerance = 1e-10;    // relative spread of the simplex values to stop
  int max_evaluations = 4000;  // per restart
  int max_restarts = 6;
};

struct NelderMeadResult {
  std::vector<double> x;
  double value = 0.0;
  int evaluations = 0;
};

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& cost,
                             std::vector<double> start, const NelderMeadOptions& options = {});

}  // namespace stemsim
