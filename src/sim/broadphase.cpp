#include "core/parallel.hpp"
#include "sim/broadphase.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cstdint>

namespace stemsim {

static_assert(sizeof(btScalar) == 8, "stemsim needs Bullet's double-precision build (bullet-float64)");

namespace {

constexpr int kSegmentGroup = 1;
constexpr int kLinkGroup = 2;

/// Body ids in Bullet's user pointer: segment s >= 0, machine link l as -(l + 1).
void* encode(std::intptr_t id) { return reinterpret_cast<void*>(id); }
std::intptr_t decode(const btBroadphaseProxy* p) {
  return reinterpret_cast<std::intptr_t>(p->m_clientObject);
}

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

/// Drops neighbouring segments of one stem (they are joined, not in contact) and link-link
/// pairs (rigid machine parts do not collide with each other).
class StemPairFilter : public btOverlapFilterCallback {
 public:
  explicit StemPairFilter(const Model& model) : model_(model) {}
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    if (!(p0->m_collisionFilterGroup & p1->m_collisionFilterMask) ||
        !(p1->m_collisionFilterGroup & p0->m_collisionFilterMask)) {
      return false;
    }
    const std::intptr_t a = decode(p0), b = decode(p1);
    if (a < 0 || b < 0) return a >= 0 || b >= 0;
    const auto& seg = model_.segments;
    return !(seg.stem[a] == seg.stem[b] && std::abs(seg.index_in_stem[a] - seg.index_in_stem[b]) <= 1);
  }

 private:
  const Model& model_;
};

}  // namespace

struct Broadphase::Bullet {
  explicit Bullet(const Model& model) : dispatcher(&configuration), filter(model) {
    broadphase.getOverlappingPairCache()->setOverlapFilterCallback(&filter);
    // Collide the trees once in calculateOverlappingPairs instead of once per setAabb:
    // the same pairs, about 3x cheaper per rebuild on a 20k-segment bed (bench/README.md).
    broadphase.m_deferedcollide = true;
    dispatcher.setDispatcherFlags(0);  // no relative contact-breaking threshold
  }
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  StemPairFilter filter;
  std::vector<btBroadphaseProxy*> segment_proxies;
  std::vector<btBroadphaseProxy*> link_proxies;  // null for links without geometry
};

Broadphase::Broadphase(const Model& model, std::vector<std::pair<Vec3, Vec3>> link_aabbs_local,
                       double skin)
    : link_aabbs_local_(std::move(link_aabbs_local)), skin_(skin) {
  // Bullet's leaf fattening and contact-breaking defaults are metre-scale (0.05 m, 0.02 m):
  // at stem scale every AABB would overlap every other. Our skin does that job instead.
  gDbvtMargin = 0.0;
  gContactBreakingThreshold = 0.0;
  bullet_ = std::make_unique<Bullet>(model);
}

Broadphase::~Broadphase() {
  if (!bullet_) return;
  for (btBroadphaseProxy* p : bullet_->segment_proxies)
    bullet_->broadphase.destroyProxy(p, &bullet_->dispatcher);
  for (btBroadphaseProxy* p : bullet_->link_proxies)
    if (p) bullet_->broadphase.destroyProxy(p, &bullet_->dispatcher);
}

namespace {
std::pair<Vec3, Vec3> world_aabb(const Eigen::Isometry3d& pose, const Vec3& lo, const Vec3& hi) {
  Vec3 wlo = Vec3::Constant(1e300), whi = Vec3::Constant(-1e300);
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    const Vec3 w = pose * corner;
    wlo = wlo.cwiseMin(w);
    whi = whi.cwiseMax(w);
  }
  return {wlo, whi};
}
}  // namespace

bool Broadphase::moved_beyond_skin(const Model& model, const State& state,
                                   const std::vector<Eigen::Isometry3d>& link_poses) const {
  const double limit2 = 0.25 * skin_ * skin_;
  const auto n = static_cast<long>(model.segments.size());
  int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved) if(n >= kParallelMinItems)
  for (long i = 0; i < n; ++i) {
    const Vec3 half = state.orientation[i] * Vec3(model.segments.half_length[i], 0, 0);
    if ((state.position[i] - half - end0_at_rebuild_[i]).squaredNorm() > limit2 ||
        (state.position[i] + half - end1_at_rebuild_[i]).squaredNorm() > limit2) {
      moved = 1;
    }
  }
  if (moved) return true;
  for (std::size_t l = 0; l < link_poses.size(); ++l) {
    const auto& [lo, hi] = link_aabbs_local_[l];
    if ((lo.array() > hi.array()).any()) continue;
    // Largest displacement of any AABB corner of the link since the rebuild.
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
      if ((link_poses[l] * corner - link_pose_at_rebuild_[l] * corner).squaredNorm() > limit2)
        return true;
    }
  }
  return false;
}

bool Broadphase::update(const Model& model, const State& state,
                        const std::vector<Eigen::Isometry3d>& link_poses) {
  if (built_ && !moved_beyond_skin(model, state, link_poses)) return false;
  rebuild(model, state, link_poses);
  return true;
}

void Broadphase::rebuild(const Model& model, const State& state,
                         const std::vector<Eigen::Isometry3d>& link_poses) {
  Bullet& b = *bullet_;
  const std::size_t n = model.segments.size();
  end0_at_rebuild_.resize(n);
  end1_at_rebuild_.resize(n);
  const double grow = 0.5 * skin_;  // each side grows by half the skin: pairs within skin
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 half = state.orientation[i] * Vec3(model.segments.half_length[i], 0, 0);
    const Vec3 e0 = state.position[i] - half, e1 = state.position[i] + half;
    end0_at_rebuild_[i] = e0;
    end1_at_rebuild_[i] = e1;
    const Vec3 r = Vec3::Constant(model.segments.radius[i] + grow);
    const Vec3 lo = e0.cwiseMin(e1) - r, hi = e0.cwiseMax(e1) + r;
    if (b.segment_proxies.size() <= i) {
      b.segment_proxies.push_back(b.broadphase.createProxy(
          bt(lo), bt(hi), CAPSULE_SHAPE_PROXYTYPE, encode(static_cast<std::intptr_t>(i)),
          kSegmentGroup, kSegmentGroup | kLinkGroup, &b.dispatcher));
    } else {
      b.broadphase.setAabb(b.segment_proxies[i], bt(lo), bt(hi), &b.dispatcher);
    }
  }
  link_pose_at_rebuild_ = link_poses;
  b.link_proxies.resize(link_poses.size(), nullptr);
  for (std::size_t l = 0; l < link_poses.size(); ++l) {
    const auto& [llo, lhi] = link_aabbs_local_[l];
    if ((llo.array() > lhi.array()).any()) continue;
    auto [lo, hi] = world_aabb(link_poses[l], llo, lhi);
    lo -= Vec3::Constant(grow);
    hi += Vec3::Constant(grow);
    if (!b.link_proxies[l]) {
      b.link_proxies[l] = b.broadphase.createProxy(
          bt(lo), bt(hi), TRIANGLE_MESH_SHAPE_PROXYTYPE,
          encode(-static_cast<std::intptr_t>(l) - 1), kLinkGroup, kSegmentGroup, &b.dispatcher);
    } else {
      b.broadphase.setAabb(b.link_proxies[l], bt(lo), bt(hi), &b.dispatcher);
    }
  }
  b.broadphase.calculateOverlappingPairs(&b.dispatcher);

  // Bullet's pair list is a superset (fattened leaves): keep pairs whose grown AABBs overlap.
  segment_pairs_.clear();
  link_pairs_.clear();
  const btBroadphasePairArray& pairs = b.broadphase.getOverlappingPairCache()->getOverlappingPairArray();
  for (int k = 0; k < pairs.size(); ++k) {
    const btBroadphaseProxy* p0 = pairs[k].m_pProxy0;
    const btBroadphaseProxy* p1 = pairs[k].m_pProxy1;
    if (!TestAabbAgainstAabb2(p0->m_aabbMin, p0->m_aabbMax, p1->m_aabbMin, p1->m_aabbMax)) continue;
    const std::intptr_t a = decode(p0), c = decode(p1);
    if (a >= 0 && c >= 0) {
      segment_pairs_.push_back({static_cast<int>(std::min(a, c)), static_cast<int>(std::max(a, c))});
    } else if (a >= 0) {
      link_pairs_.push_back({static_cast<int>(a), static_cast<int>(-c - 1)});
    } else if (c >= 0) {
      link_pairs_.push_back({static_cast<int>(c), static_cast<int>(-a - 1)});
    }
  }
  std::sort(segment_pairs_.begin(), segment_pairs_.end(),
            [](const SegmentPair& x, const SegmentPair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  std::sort(link_pairs_.begin(), link_pairs_.end(), [](const SegmentLinkPair& x, const SegmentLinkPair& y) {
    return x.segment != y.segment ? x.segment < y.segment : x.link < y.link;
  });
  built_ = true;
  ++rebuilds_;
}

}  // namespace stemsim
