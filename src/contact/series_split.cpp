#include "contact/series_split.hpp"

#include <algorithm>
#include <cmath>

namespace stemsim {

SeriesSplit split_overlap(const PlasticCurveSet& c1, double d_max1, const PlasticCurveSet& c2,
                          double d_max2, double delta) {
  if (!(delta > 0.0)) return {};
  auto f1 = [&](double x) { return c1.force(x, d_max1); };
  auto f2 = [&](double x) { return c2.force(x, d_max2); };
  if (&c1 == &c2 && d_max1 == d_max2) {
    const double half = 0.5 * delta;
    return {half, half, f1(half)};
  }
  auto g = [&](double x) { return f1(x) - f2(delta - x); };  // non-decreasing in x

  // Both forces vanish for d1 in [delta - z2, z1] (if that is not empty): its midpoint.
  const double z1 = c1.zero_force_limit(d_max1), z2 = c2.zero_force_limit(d_max2);
  if (z1 >= 0.0 && z2 >= 0.0 && z1 + z2 >= delta) {
    const double lo = std::max(0.0, delta - z2), hi = std::min(delta, z1);
    const double d1 = 0.5 * (lo + hi);
    return {d1, delta - d1, 0.0};
  }
  if (g(0.0) >= 0.0) return {0.0, delta, f2(delta)};
  if (g(delta) <= 0.0) return {delta, 0.0, f1(delta)};

  // Safeguarded Newton: stop when the forces agree to 1e-14 or the bracket is a few ulps wide
  // (1e-12 delta is reached long before either).
  double a = 0.0, b = delta;  // g(a) <= 0 <= g(b)
  double x = 0.5 * delta;
  for (int it = 0; it < 200; ++it) {
    const double f1x = f1(x), f2x = f2(delta - x), gx = f1x - f2x;
    if (std::abs(gx) <= 1e-14 * (f1x + f2x)) break;
    (gx < 0.0 ? a : b) = x;
    if (b - a <= 4e-16 * delta) break;
    const double dg = c1.slope(x, d_max1) + c2.slope(delta - x, d_max2);
    double next = dg > 0.0 ? x - gx / dg : a - 1.0;  // Newton, else bisection
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    x = next;
  }
  const double d1 = x;
  const double d2 = delta - d1;
  return {d1, d2, std::min(f1(d1), f2(d2))};
}

}  // namespace stemsim
