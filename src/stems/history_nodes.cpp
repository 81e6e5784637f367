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

}  // namespace stemsim
