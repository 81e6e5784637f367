#include "broadphase_probe.hpp"

#include <btBulletCollisionCommon.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "bullet_narrowphase.hpp"
#include "model/machine_model.hpp"

namespace stemsim::bench {

namespace {

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

/// As sim/broadphase.cpp: no neighbouring segments of one stem, no link-link pairs.
class NeighbourFilter : public btOverlapFilterCallback {
 public:
  explicit NeighbourFilter(const Model& model) : model_(model) {}
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const auto a = reinterpret_cast<std::intptr_t>(p0->m_clientObject);
    const auto b = reinterpret_cast<std::intptr_t>(p1->m_clientObject);
    if (a < 0 || b < 0) return a >= 0 || b >= 0;
    const auto& seg = model_.segments;
    return !(seg.stem[a] == seg.stem[b] &&
             std::abs(seg.index_in_stem[a] - seg.index_in_stem[b]) <= 1);
  }

 private:
  const Model& model_;
};

/// World boxes of every body at a state: segments, then links with a mesh.
std::vector<std::pair<Vec3, Vec3>> boxes(const Model& model, const State& state, double skin) {
  std::vector<std::pair<Vec3, Vec3>> out;
  const double grow = 0.5 * skin;
  for (std::size_t i = 0; i < model.segments.size(); ++i) {
    const Vec3 half = state.orientation[i] * Vec3(model.segments.half_length[i], 0, 0);
    const Vec3 e0 = state.position[i] - half, e1 = state.position[i] + half;
    const Vec3 r = Vec3::Constant(model.segments.radius[i] + grow);
    out.emplace_back(e0.cwiseMin(e1) - r, e0.cwiseMax(e1) + r);
  }
  if (!model.machine) return out;
  std::vector<double> q, qdot;
  model.machine->joint_state(state.time, q, qdot);
  const auto poses = model.machine->description.link_poses(q);
  for (std::size_t l = 0; l < poses.size(); ++l) {
    const auto& mesh = model.machine->link_mesh[l];
    if (!mesh || mesh->triangle_count() == 0) continue;
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int c = 0; c < 8; ++c) {
      const Aabb& b = mesh->local_aabb();
      const Vec3 corner((c & 1) ? b.hi.x() : b.lo.x(), (c & 2) ? b.hi.y() : b.lo.y(),
                        (c & 4) ? b.hi.z() : b.lo.z());
      lo = lo.cwiseMin(poses[l] * corner);
      hi = hi.cwiseMax(poses[l] * corner);
    }
    out.emplace_back(lo - Vec3::Constant(grow), hi + Vec3::Constant(grow));
  }
  return out;
}

void time_one(const Model& model, const std::vector<std::pair<Vec3, Vec3>>& from,
              const std::vector<std::pair<Vec3, Vec3>>& to, bool deferred, double& seconds,
              long& pairs) {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  const btScalar saved_margin = gDbvtMargin;
  gDbvtMargin = 0.0;  // Bullet's 0.05 m leaf fattening is metre-scale (dependency-notes.md)
  btDbvtBroadphase broadphase;
  NeighbourFilter filter(model);
  broadphase.getOverlappingPairCache()->setOverlapFilterCallback(&filter);
  broadphase.m_deferedcollide = deferred;
  const auto segments = static_cast<std::intptr_t>(model.segments.size());
  std::vector<btBroadphaseProxy*> proxies;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const auto id = static_cast<std::intptr_t>(i) < segments
                        ? static_cast<std::intptr_t>(i)
                        : -(static_cast<std::intptr_t>(i) - segments) - 1;
    const int group = id >= 0 ? 1 : 2, mask = id >= 0 ? 3 : 1;
    proxies.push_back(broadphase.createProxy(bt(from[i].first), bt(from[i].second),
                                             CAPSULE_SHAPE_PROXYTYPE, reinterpret_cast<void*>(id),
                                             group, mask, &dispatcher));
  }
  broadphase.calculateOverlappingPairs(&dispatcher);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < to.size(); ++i) {
    broadphase.setAabb(proxies[i], bt(to[i].first), bt(to[i].second), &dispatcher);
  }
  broadphase.calculateOverlappingPairs(&dispatcher);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const btBroadphasePairArray& array =
      broadphase.getOverlappingPairCache()->getOverlappingPairArray();
  pairs = 0;
  for (int k = 0; k < array.size(); ++k) {
    pairs += TestAabbAgainstAabb2(array[k].m_pProxy0->m_aabbMin, array[k].m_pProxy0->m_aabbMax,
                                  array[k].m_pProxy1->m_aabbMin, array[k].m_pProxy1->m_aabbMax);
  }
  remove_all_pairs(*broadphase.getOverlappingPairCache(), dispatcher);
  for (btBroadphaseProxy* p : proxies) broadphase.destroyProxy(p, &dispatcher);
  gDbvtMargin = saved_margin;
}

}  // namespace

RebuildTiming time_dbvt_rebuild(const Model& model, const State& from, const State& to,
                                double skin) {
  const auto a = boxes(model, from, skin), b = boxes(model, to, skin);
  RebuildTiming t;
  time_one(model, a, b, false, t.immediate_s, t.immediate_pairs);
  time_one(model, a, b, true, t.deferred_s, t.deferred_pairs);
  return t;
}

}  // namespace stemsim::bench
