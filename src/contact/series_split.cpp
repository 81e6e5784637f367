#include "contact/series_split.hpp"

#include <algorithm>
#include <cmath>

namespace stemsim {

SeriesSplit split_overlap(const PlasticCurveSet& c1, double d_max1, const PlasticCurveSet& c2,
                          double d_max2, double delta) {
  return split_overlap(c1, c1.branch(d_max1), c2, c2.branch(d_max2), delta);
}

SeriesSplit split_overlap(const PlasticCurveSet& c1, const PlasticCurveSet::Branch& b1,
                          const PlasticCurveSet& c2, const PlasticCurveSet::Branch& b2,
                          double delta) {
  if (!(delta > 0.0)) return {};
  const double half = 0.5 * delta;
  auto at = [&](double d1, const PlasticCurveSet::State& s1, const PlasticCurveSet::State& s2) {
    return SeriesSplit{d1, delta - d1, std::min(s1.force, s2.force), s1, s2};
  };
  if (&c1 == &c2 && (b1.d_max == b2.d_max || (half >= b1.d_max && half >= b2.d_max))) {
    // One function on both sides (same curve, same branch): the root is the midpoint.
    const PlasticCurveSet::State s = c1.evaluate(half, b1.d_max >= b2.d_max ? b1 : b2);
    return {half, half, s.force, s, s};
  }
  // Both forces vanish for d1 in [delta - z2, z1] (if that is not empty): its midpoint.
  double d1 = 0.0;
  if (split_in_zero_interval(c1.zero_force_limit(b1), c2.zero_force_limit(b2), delta, d1))
    return at(d1, c1.evaluate(d1, b1), c2.evaluate(delta - d1, b2));
  // Both parts on their unloading branches with one exponent n: f_i^(1/n) = a_i (d_i - d_p,i)
  // is linear, so a_1 (x - d_p,1) = a_2 (delta - x - d_p,2) gives the root directly; it holds
  // if each part lands inside its branch, d_p,i <= d_i <= d_max,i.
  if (b1.unloading() && b2.unloading() && c1.unload_exponent() == c2.unload_exponent()) {
    const double a1 = c1.branch_root_slope(b1), a2 = c2.branch_root_slope(b2);
    const double x = (a1 * b1.d_p + a2 * (delta - b2.d_p)) / (a1 + a2);
    if (x >= b1.d_p && x <= b1.d_max && delta - x >= b2.d_p && delta - x <= b2.d_max)
      return at(x, c1.evaluate(x, b1), c2.evaluate(delta - x, b2));
  }
  // g(x) = f_1(x) - f_2(delta - x) is non-decreasing in x.
  {
    const PlasticCurveSet::State s1 = c1.evaluate(0.0, b1), s2 = c2.evaluate(delta, b2);
    if (s1.force - s2.force >= 0.0) return at(0.0, s1, s2);
  }
  {
    const PlasticCurveSet::State s1 = c1.evaluate(delta, b1), s2 = c2.evaluate(0.0, b2);
    if (s1.force - s2.force <= 0.0) return at(delta, s1, s2);
  }

  // Safeguarded Newton: stop when the forces agree to 1e-14 or the bracket is a few ulps wide
  // (1e-12 delta is reached long before either).
  double a = 0.0, b = delta;  // g(a) <= 0 <= g(b)
  double x = half;
  PlasticCurveSet::State s1, s2;
  double evaluated_at = -1.0;
  for (int it = 0; it < 200; ++it) {
    evaluated_at = x;
    s1 = c1.evaluate(x, b1);
    s2 = c2.evaluate(delta - x, b2);
    const double gx = s1.force - s2.force;
    if (std::abs(gx) <= 1e-14 * (s1.force + s2.force)) break;
    (gx < 0.0 ? a : b) = x;
    if (b - a <= 4e-16 * delta) break;
    const double dg = s1.slope + s2.slope;
    double next = dg > 0.0 ? x - gx / dg : a - 1.0;  // Newton, else bisection
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    x = next;
  }
  if (x != evaluated_at) return at(x, c1.evaluate(x, b1), c2.evaluate(delta - x, b2));
  return at(x, s1, s2);
}

}  // namespace stemsim
