#pragma once
// Model + state -> the plain records the output writers take.
#include <vector>

#include "output/records.hpp"
#include "sim/simulation.hpp"

namespace stemsim {

/// One record per segment: axis end points, radius, and the largest d_max / d_p and any damage
/// over the segment's history stations.
std::vector<SegmentRecord> segment_records(const Simulation& sim);

/// Machine link surfaces in the world frame at the current poses.
std::vector<SurfaceRecord> surface_records(const Simulation& sim);

/// Damaged stem length / total stem length.
double damaged_length_fraction(const Model& model, const State& state);

}  // namespace stemsim
