#pragma once
// The pieces of a line quadrature along a segment axis (axis_quadrature.hpp), shared by the
// stem-pair and the mesh quadrature: clipping an interval by a quadratic distance, 2-point
// Gauss-Legendre per piece between history nodes, and the nodes just past a run's ends.
#include <algorithm>
#include <array>
#include <cmath>

#include "contact_stage/axis_quadrature.hpp"
#include "model/model.hpp"
#include "stems/history_nodes.hpp"

namespace stemsim::axis_pieces {

// Gauss–Legendre on [-1, 1], 2 points (exact for cubics).
inline constexpr std::array<double, 2> kGauss2Node = {-0.5773502691896258, 0.5773502691896258};

/// Intersection of [lo, hi] with {s : A s^2 + 2 B s + C < 0}; false if empty.
inline bool clip_quadratic(double A, double B, double C, double& lo, double& hi) {
  constexpr double kFlat = 1e-18;
  if (A <= kFlat) {
    // Parallel axes: the distance is constant (B ~ 0) or linear.
    if (std::abs(B) <= kFlat) return C < 0.0;
    const double root = -C / (2.0 * B);
    if (B > 0.0) hi = std::min(hi, root); else lo = std::max(lo, root);
    return lo < hi;
  }
  const double disc = B * B - A * C;
  if (disc <= 0.0) return false;
  const double sq = std::sqrt(disc);
  lo = std::max(lo, (-B - sq) / A);
  hi = std::min(hi, (-B + sq) / A);
  return lo < hi;
}

/// Where in [lo, hi] A s^2 + 2 B s + C takes its minimum (A >= 0; the lower end on a tie).
inline double quadratic_argmin(double A, double B, double C, double lo, double hi) {
  auto value = [&](double s) { return (A * s + 2.0 * B) * s + C; };
  double best_s = value(hi) < value(lo) ? hi : lo;
  if (A > 1e-18) {
    const double s = -B / A;
    if (s > lo && s < hi && value(s) < value(best_s)) best_s = s;
  }
  return best_s;
}

/// min over s in [lo, hi] of A s^2 + 2 B s + C (A >= 0).
inline double quadratic_min(double A, double B, double C, double lo, double hi) {
  const double s = quadratic_argmin(A, B, C, lo, hi);
  return (A * s + 2.0 * B) * s + C;
}

/// The pieces of [lo, hi] between the history nodes of `segment` (and lo, hi), each with its
/// 2-point Gauss nodes (the midpoint where the overlap is linear): calls emit(s, weight) in
/// increasing s.
template <class Emit>
void for_each_gauss_point(const Model& model, int segment, double lo, double hi, Emit&& emit,
                          bool linear_overlap = false) {
  const int k = model.stations_per_segment;
  const double spacing = 2.0 * model.segments.half_length[segment] / k;  // m between nodes
  // Node j sits at (j + 1/2) spacing; the first node above lo:
  int j = static_cast<int>(std::floor(lo / spacing - 0.5)) + 1;
  double a = lo;
  while (a < hi) {
    double b = hi;
    if (j < k) b = std::min(hi, (j + 0.5) * spacing);
    if (b <= a) {  // node at (or before) a
      ++j;
      continue;
    }
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    if (linear_overlap) {
      // Overlap and interpolated history both linear on the piece: the midpoint rule is exact
      // for the linear part of the integrand and its error, h^3/24 f'', is below rounding for
      // the slowly curving laws across a fraction of a millimetre.
      emit(mid, 2.0 * half);
    } else {
      for (const double node : kGauss2Node) emit(mid + half * node, half);
    }
    a = b;
    ++j;
  }
}

/// The node just below lo and just above hi (local indices, may lie in a neighbour segment),
/// with the signed overlap `overlap_at(s)` there (negative past a contact edge), so that every
/// point of the run lies between written nodes.
template <class OverlapAt>
void mark_outside_nodes(const Model& model, AxisRun& run, OverlapAt&& overlap_at) {
  const int k = model.stations_per_segment;
  const double spacing = 2.0 * model.segments.half_length[run.segment] / k;
  {
    const int j = static_cast<int>(std::ceil(run.lo / spacing - 0.5)) - 1;
    const double s = (j + 0.5) * spacing;
    run.lo_out_node = s < run.lo ? node_station(model, run.segment, j) : -1;
    if (run.lo_out_node >= 0) run.lo_out_overlap = overlap_at(s);
  }
  {
    const int j = static_cast<int>(std::floor(run.hi / spacing - 0.5)) + 1;
    const double s = (j + 0.5) * spacing;
    run.hi_out_node = s > run.hi ? node_station(model, run.segment, j) : -1;
    if (run.hi_out_node >= 0) run.hi_out_overlap = overlap_at(s);
  }
}

}  // namespace stemsim::axis_pieces
