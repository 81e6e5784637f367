#pragma once
// Bullet's own narrowphase on the same configuration and the same candidate pairs
// (dependency-notes.md): every segment a btCapsuleShapeX in a btCollisionWorld (double build),
// every machine link a btBvhTriangleMeshShape at its pose; an overlap filter admits exactly our
// candidate pairs, so both sides process the same pair list; then
// dispatchAllCollisionPairs() is timed (first call: creates the collision algorithms and
// persistent manifolds; then repeated calls on the same configuration, the steady state).
#include "own_narrowphase.hpp"

class btOverlappingPairCache;
class btDispatcher;

namespace stemsim::bench {

struct BulletKindTiming {
  long pairs = 0;                 // overlapping pairs Bullet dispatched
  long touching = 0;              // manifolds with at least one contact point
  long contact_points = 0;        // points in all manifolds
  double update_aabbs_s = 0.0;    // s, btCollisionWorld::updateAabbs
  double pair_pass_s = 0.0;       // s, computeOverlappingPairs
  double first_dispatch_s = 0.0;  // s, first dispatchAllCollisionPairs (allocations)
  double dispatch_s = 0.0;        // s, best repeated dispatchAllCollisionPairs
  double ns_per_pair() const { return pairs > 0 ? 1e9 * dispatch_s / pairs : 0.0; }
  double first_ns_per_pair() const { return pairs > 0 ? 1e9 * first_dispatch_s / pairs : 0.0; }
};

struct BulletNarrowphaseTiming {
  BulletKindTiming stem;  // capsule-capsule pairs
  BulletKindTiming mesh;  // capsule-triangle-mesh pairs
  /// ns per pair over both kinds (steady dispatch).
  double all_ns_per_pair() const {
    const long pairs = stem.pairs + mesh.pairs;
    return pairs > 0 ? 1e9 * (stem.dispatch_s + mesh.dispatch_s) / pairs : 0.0;
  }
};

/// Removes every pair of a pair cache in one pass (and frees its collision algorithms), so
/// that destroying the proxies afterwards does not scan the pair list once per proxy.
void remove_all_pairs(btOverlappingPairCache& cache, btDispatcher& dispatcher);

BulletNarrowphaseTiming time_bullet_narrowphase(const Model& model, const State& state,
                                                const CandidatePairs& pairs, int repeats);

}  // namespace stemsim::bench
