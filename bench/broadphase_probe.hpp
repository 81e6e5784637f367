#pragma once
// What a pair-list rebuild would cost inside Bullet's btDbvtBroadphase (its hashed pair cache,
// updated pair by pair), for comparison with sim/broadphase.cpp (a btDbvt queried in parallel):
// the same AABBs (segment boxes grown by half the skin, link boxes, neighbouring segments
// filtered), moved from one state to another, with btDbvtBroadphase::m_deferedcollide false
// (Bullet's default: every setAabb runs a tree query for its proxy) and true (one tree-tree
// pass in calculateOverlappingPairs).
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim::bench {

struct RebuildTiming {
  double immediate_s = 0.0;  // s, setAabb of every proxy + calculateOverlappingPairs, default
  double deferred_s = 0.0;   // s, the same with m_deferedcollide = true
  long immediate_pairs = 0;  // pairs whose boxes overlap after the move (exact AABB test)
  long deferred_pairs = 0;
};

/// Proxies at state `from`, then the timed move to state `to`.
RebuildTiming time_dbvt_rebuild(const Model& model, const State& from, const State& to,
                                double skin);

}  // namespace stemsim::bench
