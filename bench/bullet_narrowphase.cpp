#include "bullet_narrowphase.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <unordered_set>

#include "model/machine_model.hpp"

namespace stemsim::bench {

static_assert(sizeof(btScalar) == 8, "the benchmark needs Bullet's double build (bullet-float64)");

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
btTransform bt(const Eigen::Isometry3d& pose) {
  const Quat q(pose.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(Vec3(pose.translation())));
}

/// Body ids in user index: segment s >= 0, machine link l as -(l + 1).
std::uint64_t pair_key(int x, int y) {
  const auto lo = static_cast<std::uint32_t>(std::min(x, y));
  const auto hi = static_cast<std::uint32_t>(std::max(x, y));
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

/// Admits exactly the listed pairs (ours), so Bullet dispatches the same pair list.
class ListedPairs : public btOverlapFilterCallback {
 public:
  explicit ListedPairs(std::unordered_set<std::uint64_t> keys) : keys_(std::move(keys)) {}
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const auto* a = static_cast<const btCollisionObject*>(p0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(p1->m_clientObject);
    return keys_.count(pair_key(a->getUserIndex(), b->getUserIndex())) > 0;
  }

 private:
  std::unordered_set<std::uint64_t> keys_;
};

/// A link mesh as Bullet holds it (vertex and index arrays must outlive the shape).
struct BulletMesh {
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  explicit BulletMesh(const TriangleMesh& mesh) {
    for (const Vec3& v : mesh.vertices()) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
    for (const auto& t : mesh.triangles()) indices.insert(indices.end(), {t[0], t[1], t[2]});
    array = std::make_unique<btTriangleIndexVertexArray>(
        mesh.triangle_count(), indices.data(), static_cast<int>(3 * sizeof(int)),
        mesh.vertex_count(), vertices.data(), static_cast<int>(3 * sizeof(btScalar)));
    shape = std::make_unique<btBvhTriangleMeshShape>(array.get(), true, true);
  }
};

/// One collision world holding every segment and (with_links) every link mesh, dispatching
/// only `keys`.
BulletKindTiming time_world(const Model& model, const State& state, bool with_links,
                            std::unordered_set<std::uint64_t> keys, double skin, int repeats) {
  // Bullet grows every AABB by gContactBreakingThreshold in updateAabbs; half the skin, as our
  // broadphase grows its boxes, so the admitted pairs are the same set.
  const btScalar saved_threshold = gContactBreakingThreshold;
  gContactBreakingThreshold = 0.5 * skin;
  // btDbvtBroadphase fattens every leaf by gDbvtMargin (0.05 m): at stem scale every box would
  // overlap every other (dependency-notes.md). The skin above does that job.
  const btScalar saved_margin = gDbvtMargin;
  gDbvtMargin = 0.0;

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  dispatcher.setDispatcherFlags(0);  // no relative contact-breaking threshold (stem scale)
  btDbvtBroadphase broadphase;
  ListedPairs filter(std::move(keys));
  broadphase.getOverlappingPairCache()->setOverlapFilterCallback(&filter);
  btCollisionWorld world(&dispatcher, &broadphase, &configuration);

  const auto& seg = model.segments;
  std::map<std::pair<double, double>, std::unique_ptr<btCapsuleShapeX>> capsules;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    auto& shape = capsules[{seg.radius[i], seg.half_length[i]}];
    if (!shape) shape = std::make_unique<btCapsuleShapeX>(seg.radius[i], 2.0 * seg.half_length[i]);
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape.get());
    obj->setCollisionFlags(0);  // a moving body, not static
    const Quat& q = state.orientation[i];
    obj->setWorldTransform(
        btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(state.position[i])));
    obj->setUserIndex(static_cast<int>(i));
    world.addCollisionObject(obj.get());
    objects.push_back(std::move(obj));
  }
  std::vector<std::unique_ptr<BulletMesh>> meshes;
  if (with_links && model.machine) {
    const MachineModel& machine = *model.machine;
    std::vector<double> q, qdot;
    machine.joint_state(state.time, q, qdot);
    const auto poses = machine.description.link_poses(q);
    for (std::size_t l = 0; l < machine.link_mesh.size(); ++l) {
      if (!machine.link_mesh[l] || machine.link_mesh[l]->triangle_count() == 0) continue;
      meshes.push_back(std::make_unique<BulletMesh>(*machine.link_mesh[l]));
      auto obj = std::make_unique<btCollisionObject>();
      obj->setCollisionShape(meshes.back()->shape.get());
      obj->setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
      obj->setWorldTransform(bt(poses[l]));
      obj->setUserIndex(-static_cast<int>(l) - 1);
      world.addCollisionObject(obj.get());
      objects.push_back(std::move(obj));
    }
  }

  BulletKindTiming t;
  auto t0 = Clock::now();
  world.updateAabbs();
  t.update_aabbs_s = seconds_since(t0);
  t0 = Clock::now();
  world.computeOverlappingPairs();
  t.pair_pass_s = seconds_since(t0);
  t.pairs = world.getPairCache()->getNumOverlappingPairs();
  btDispatcherInfo& info = world.getDispatchInfo();
  t0 = Clock::now();
  dispatcher.dispatchAllCollisionPairs(world.getPairCache(), info, &dispatcher);
  t.first_dispatch_s = seconds_since(t0);
  t.dispatch_s = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r) {
    t0 = Clock::now();
    dispatcher.dispatchAllCollisionPairs(world.getPairCache(), info, &dispatcher);
    t.dispatch_s = std::min(t.dispatch_s, seconds_since(t0));
  }
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const int n = dispatcher.getManifoldByIndexInternal(m)->getNumContacts();
    t.contact_points += n;
    t.touching += n > 0;
  }
  // Drop every pair in one pass first: removing an object scans the whole pair cache, which
  // for 20,000 objects and 10^5 pairs would take longer than the measurement.
  remove_all_pairs(*world.getPairCache(), dispatcher);
  for (auto& obj : objects) world.removeCollisionObject(obj.get());
  gContactBreakingThreshold = saved_threshold;
  gDbvtMargin = saved_margin;
  return t;
}

}  // namespace

void remove_all_pairs(btOverlappingPairCache& cache, btDispatcher& dispatcher) {
  struct RemoveEvery : btOverlapCallback {
    bool processOverlap(btBroadphasePair&) override { return true; }
  } every;
  cache.processAllOverlappingPairs(&every, &dispatcher);
}

BulletNarrowphaseTiming time_bullet_narrowphase(const Model& model, const State& state,
                                                const CandidatePairs& pairs, int repeats) {
  std::unordered_set<std::uint64_t> stem_keys, link_keys;
  for (const SegmentPair& p : pairs.stem_pairs) stem_keys.insert(pair_key(p.a, p.b));
  for (const SegmentLinkPair& p : pairs.link_pairs)
    link_keys.insert(pair_key(p.segment, -p.link - 1));
  BulletNarrowphaseTiming out;
  out.stem = time_world(model, state, false, std::move(stem_keys), pairs.skin, repeats);
  out.mesh = time_world(model, state, true, std::move(link_keys), pairs.skin, repeats);
  return out;
}

}  // namespace stemsim::bench
