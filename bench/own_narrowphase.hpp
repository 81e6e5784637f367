#pragma once
// Our narrowphase measured on one frozen configuration, single-threaded: the candidate pairs
// of the broadphase (same skin as the contact stage), then per pair the axis quadrature
// (segment–segment or segment–mesh, sim/axis_quadrature.hpp) and the contact law
// (sim/contact_evaluation.hpp) exactly as sim/contact_stage.cpp does them, timed apart.
#include <vector>

#include "collision/broadphase.hpp"
#include "contact_stage/contact_matrix.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim::bench {

struct CandidatePairs {
  std::vector<SegmentPair> stem_pairs;      // segment-segment
  std::vector<SegmentLinkPair> link_pairs;  // segment-machine link
  double skin = 0.0;                        // m, the Verlet skin used
  double seconds = 0.0;                     // s, one full broadphase rebuild
};

/// The candidate pairs of the contact stage at this state (one Broadphase rebuild).
CandidatePairs candidate_pairs(const Model& model, const State& state);

struct PairKindTiming {
  long pairs = 0;                     // candidate pairs of this kind
  long active = 0;                    // pairs with a contact force
  double geometry_ns = 0.0;           // ns per candidate pair: quadrature (and mesh BVH query)
  double total_ns = 0.0;              // ns per candidate pair: quadrature + contact law
  double law_ns_per_active() const {  // ns per active contact spent in the contact law
    return active > 0 ? (total_ns - geometry_ns) * pairs / active : 0.0;
  }
  double total_ns_per_active() const { return active > 0 ? total_ns * pairs / active : 0.0; }
};

struct OwnNarrowphaseTiming {
  PairKindTiming stem;  // segment-segment pairs
  PairKindTiming mesh;  // segment-mesh pairs
  double all_ns_per_pair() const {
    const long n = stem.pairs + mesh.pairs;
    return n > 0 ? (stem.total_ns * stem.pairs + mesh.total_ns * mesh.pairs) / n : 0.0;
  }
  double all_geometry_ns_per_pair() const {
    const long n = stem.pairs + mesh.pairs;
    return n > 0 ? (stem.geometry_ns * stem.pairs + mesh.geometry_ns * mesh.pairs) / n : 0.0;
  }
};

/// Times `repeats` passes over the pairs with the laws of `laws` (the model's own matrix, or
/// another one compiled for the same model, e.g. the linear law); best pass of each kind.
OwnNarrowphaseTiming time_own_narrowphase(const Model& model, const State& state,
                                          const ContactMatrix& laws, const CandidatePairs& pairs,
                                          int repeats);

}  // namespace stemsim::bench
