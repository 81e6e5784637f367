#pragma once
// Stem–stem overlap shared in series (physics.md §2): the two cross-sections carry the same
// force per length, f_1(d_1) = f_2(d_2), and their deformations add up to the overlap,
// d_1 + d_2 = delta. Each stem's history then advances with its own part.
#include "contact/plastic_curve_set.hpp"

namespace stemsim {

struct SeriesSplit {
  double d1 = 0.0;     // m, deformation of stem 1
  double d2 = 0.0;     // m, deformation of stem 2 (= delta - d1)
  double force = 0.0;  // N/m, common force per length
  PlasticCurveSet::State state1, state2;  // each stem's curve at its own part
};

/// Both forces vanish for d_1 in [delta - z2, z1] (z_i: each side's zero_force_limit) if that
/// interval is not empty; then true and d1 = its midpoint (both slopes and energies are 0
/// there too). z_i < 0: that side has force at d = 0.
inline bool split_in_zero_interval(double z1, double z2, double delta, double& d1) {
  if (!(z1 >= 0.0 && z2 >= 0.0 && z1 + z2 >= delta)) return false;
  const double lo = delta - z2 > 0.0 ? delta - z2 : 0.0, hi = z1 < delta ? z1 : delta;
  d1 = 0.5 * (lo + hi);
  return true;
}

/// Solves f_1(d_1, d_max1) = f_2(delta - d_1, d_max2) for d_1 in [0, delta] (the difference is
/// monotone in d_1): safeguarded Newton with a bisection bracket until the forces agree to
/// 1e-14 relative (or the bracket is ulps wide; far below 1e-12 delta). Fast path: the same
/// curve-set object with both parts on the virgin curve at delta / 2 (or the same d_max) ->
/// delta / 2 each. If the root is an interval where both forces are 0 (both stems unloaded
/// below their residual deformation), its midpoint. Both parts on unloading branches with one
/// exponent: closed form (f^(1/n_u) is linear in d there). If even d_1 = 0 (or delta) leaves one stem
/// stronger (a table with f(0) > 0), that end, with the force of the weaker stem.
/// delta <= 0 -> all zero.
SeriesSplit split_overlap(const PlasticCurveSet& curves1, double d_max1,
                          const PlasticCurveSet& curves2, double d_max2, double delta);

/// The same with each side's branch under its history already looked up
/// (PlasticCurveSet::branch): the form for many overlaps at one pair of locations.
SeriesSplit split_overlap(const PlasticCurveSet& curves1, const PlasticCurveSet::Branch& branch1,
                          const PlasticCurveSet& curves2, const PlasticCurveSet::Branch& branch2,
                          double delta);

}  // namespace stemsim
