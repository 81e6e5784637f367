#pragma once
// The plastic history of a stem (physics.md §3): each segment carries k history nodes (model
// stations_per_segment) at the centres of k equal pieces of its axis; a point of the axis reads
// d_max interpolated linearly between the two nearest nodes of its stem. History belongs to the
// stem location: it outlives contacts and every partner sees it.
#include <cmath>

#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// Where a point of a stem axis reads its plastic history: linear interpolation between the
/// two nearest history nodes of its stem (nodes at the centres of the k equal pieces of each
/// segment; constant past the first and last node of a stem).
struct HistoryAt {
  int lo = -1, hi = -1;  // history node (station) indices; lo == hi past a stem's end node
  double frac = 0.0;     // weight of hi, in [0, 1)
  /// m, >= 0. Nodes keep the largest *signed* deformation their location saw (negative: the
  /// profile's continuation just past a contact edge), so the interpolant stays below a concave
  /// contact profile up to its edges; a node no contact has reached holds kUntouched.
  double d_max(const State& s) const {
    const double d = frac == 0.0 ? s.d_max[lo] : (1.0 - frac) * s.d_max[lo] + frac * s.d_max[hi];
    return d > 0.0 ? d : 0.0;
  }
  /// The nearer node's damage flag.
  bool damaged(const State& s) const { return s.damaged[frac < 0.5 ? lo : hi] != 0; }
};
/// history_at's constants for one segment, looked up once for all the points of a contact.
struct HistoryGrid {
  int k = 0;              // nodes per segment
  int base = 0;           // station of the segment's node 0
  int first = 0, last = 0;  // the stem's first and last station
  double length = 0.0;    // m, the segment's axis length
  /// The history point at s (m along the segment's axis from its start).
  HistoryAt at(double s) const {
    const double u = s / length * k - 0.5;  // in node spacings from node 0 of the segment
    const double j = std::floor(u);
    HistoryAt h;
    h.lo = base + static_cast<int>(j);
    h.hi = h.lo + 1;
    h.frac = u - j;
    if (h.lo < first) {
      h.lo = h.hi = first;
      h.frac = 0.0;
    } else if (h.hi > last) {
      h.lo = h.hi = last;
      h.frac = 0.0;
    }
    return h;
  }
};

inline HistoryGrid history_grid(const Model& model, int segment) {
  HistoryGrid g;
  g.k = model.stations_per_segment;
  g.length = 2.0 * model.segments.half_length[segment];
  g.base = segment * g.k;
  const StemInfo& stem = model.stems[model.segments.stem[segment]];
  g.first = stem.first_segment * g.k;
  g.last = (stem.first_segment + stem.segment_count) * g.k - 1;
  return g;
}

/// HistoryAt for the point s (m from the segment's start) of a segment's axis.
inline HistoryAt history_at(const Model& model, int segment, double s) {
  return history_grid(model, segment).at(s);
}
/// Most history nodes per segment (scenario simulation.history_stations).
inline constexpr int kMaxHistoryNodes = SimulationSpec::kMaxHistoryStations;
/// The d_max of a history node that no contact has reached yet (m): below any signed
/// deformation a contact writes.
inline constexpr double kUntouched = -1.0;
/// The station index of node j (may be -1 or k: the neighbour segment's) of a segment, -1 if
/// that lies outside the segment's stem.
int node_station(const Model& model, int segment, int j);
/// m from the segment's start to history node j (0..k-1) of it: (j + 1/2) l / k.
inline double node_position(const Model& model, int segment, int j) {
  return (j + 0.5) * 2.0 * model.segments.half_length[segment] / model.stations_per_segment;
}

}  // namespace stemsim
