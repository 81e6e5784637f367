#include "fit/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace stemsim {

namespace {

using Point = std::vector<double>;

Point affine(const Point& a, const Point& b, double t) {  // a + t (b - a)
  Point p(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) p[i] = a[i] + t * (b[i] - a[i]);
  return p;
}

/// One Nelder–Mead run from `start`.
NelderMeadResult run(const std::function<double(const Point&)>& cost, const Point& start,
                     const NelderMeadOptions& o) {
  const std::size_t n = start.size();
  int evaluations = 0;
  auto f = [&](const Point& p) {
    ++evaluations;
    const double v = cost(p);
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };
  std::vector<Point> simplex{start};
  for (std::size_t i = 0; i < n; ++i) {
    Point p = start;
    p[i] += o.initial_step;
    simplex.push_back(p);
  }
  std::vector<double> value(n + 1);
  for (std::size_t i = 0; i <= n; ++i) value[i] = f(simplex[i]);
  std::vector<std::size_t> order(n + 1);

  while (evaluations < o.max_evaluations) {
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return value[a] < value[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[n - 1];
    const double spread = std::abs(value[worst] - value[best]);
    if (std::isfinite(value[worst]) &&
        spread <= o.tolerance * (std::abs(value[best]) + std::abs(value[worst])) + 1e-300)
      break;
    Point centroid(n, 0.0);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i) centroid[i] += simplex[order[k]][i] / double(n);

    const Point reflected = affine(centroid, simplex[worst], -1.0);
    const double fr = f(reflected);
    if (fr < value[best]) {
      const Point expanded = affine(centroid, simplex[worst], -2.0);
      const double fe = f(expanded);
      if (fe < fr) {
        simplex[worst] = expanded, value[worst] = fe;
      } else {
        simplex[worst] = reflected, value[worst] = fr;
      }
      continue;
    }
    if (fr < value[second]) {
      simplex[worst] = reflected, value[worst] = fr;
      continue;
    }
    const bool outside = fr < value[worst];
    const Point contracted = affine(centroid, outside ? reflected : simplex[worst], 0.5);
    const double fc = f(contracted);
    if (fc < (outside ? fr : value[worst])) {
      simplex[worst] = contracted, value[worst] = fc;
      continue;
    }
    for (std::size_t k = 1; k <= n; ++k) {  // shrink towards the best point
      const std::size_t j = order[k];
      simplex[j] = affine(simplex[best], simplex[j], 0.5);
      value[j] = f(simplex[j]);
    }
  }
  const auto best = std::min_element(value.begin(), value.end()) - value.begin();
  return {simplex[static_cast<std::size_t>(best)], value[static_cast<std::size_t>(best)],
          evaluations};
}

}  // namespace

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& cost,
                             std::vector<double> start, const NelderMeadOptions& options) {
  NelderMeadResult result{start, cost(start), 1};
  for (int restart = 0; restart <= options.max_restarts; ++restart) {
    NelderMeadResult r = run(cost, result.x, options);
    const int total = result.evaluations + r.evaluations;
    const bool improved = r.value < result.value - 1e-12 * std::abs(result.value);
    if (r.value <= result.value) result = std::move(r);
    result.evaluations = total;
    if (!improved) break;
  }
  return result;
}

}  // namespace stemsim
