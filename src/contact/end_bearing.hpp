#pragma once
// The end-contact law of a stem (physics.md §2 "Stem ends"; README "Contact laws"): a cut tube
// end pressed end-on bears on its wall, axially, not on the flattening ring of the transverse
// per-length law. Point-like and linear elastic:
//   F = w(c) k_end delta,   k_end = E A_wall / D   (stems/tube_section.hpp),
// delta the overlap of the end's capsule cap (m). c = cos of the angle between the stem's
// outward axis at that end and the direction into the partner (1 end-on, 0 lying along it);
// w(c) rises smoothly (C^1) from 0 at 60 degrees off end-on to 1 at 30 degrees: a stem tilted
// less than 30 degrees from the surface touches with the rim of its end and is carried by the
// transverse law alone. End to end, the two ends act in series with w(c_1) w(c_2).
#include <algorithm>

namespace stemsim {

/// w(c): 0 for c <= cos 60 deg, 1 for c >= cos 30 deg, smoothstep 3 x^2 - 2 x^3 between.
inline double end_on_weight(double c) {
  constexpr double kLow = 0.5;                  // cos 60 deg
  constexpr double kHigh = 0.8660254037844386;  // cos 30 deg
  const double x = std::clamp((c - kLow) / (kHigh - kLow), 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

/// Two ends in series: k_1 k_2 / (k_1 + k_2) (N/m); 0 if either is 0.
inline double ends_in_series(double k1, double k2) {
  return k1 > 0.0 && k2 > 0.0 ? k1 * k2 / (k1 + k2) : 0.0;
}

}  // namespace stemsim
