#include "stems/history_nodes.hpp"

#include <cmath>

namespace stemsim {

int node_station(const Model& model, int segment, int j) {
  const int k = model.stations_per_segment;
  const StemInfo& stem = model.stems[model.segments.stem[segment]];
  const int station = segment * k + j;
  if (station < stem.first_segment * k || station >= (stem.first_segment + stem.segment_count) * k) return -1;
  return station;
}

HistoryAt history_at(const Model& model, int segment, double s) {
  const int k = model.stations_per_segment;
  const double l = 2.0 * model.segments.half_length[segment];
  const double u = s / l * k - 0.5;  // in node spacings from node 0 of the segment
  const double j = std::floor(u);
  HistoryAt h;
  h.lo = segment * k + static_cast<int>(j);
  h.hi = h.lo + 1;
  h.frac = u - j;
  const StemInfo& stem = model.stems[model.segments.stem[segment]];
  const int first = stem.first_segment * k;
  const int last = (stem.first_segment + stem.segment_count) * k - 1;
  if (h.lo < first) {
    h.lo = h.hi = first;
    h.frac = 0.0;
  } else if (h.hi > last) {
    h.lo = h.hi = last;
    h.frac = 0.0;
  }
  return h;
}

}  // namespace stemsim
