#include "collision/broadphase.hpp"

#include <atomic>

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include <algorithm>
#include <cstdint>

#include "core/parallel.hpp"
#include "collision/tree_pair_search.hpp"

namespace stemsim {

static_assert(sizeof(btScalar) == 8, "stemsim needs Bullet's double-precision build (bullet-float64)");

namespace {

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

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

/// Leaves per group merged bottom-up in the tree build (see Broadphase::rebuild).
constexpr int kBottomUpLeaves = 16;
/// Pair-list rebuilds per fresh tree build; the others refit the tree (Broadphase::rebuild).
constexpr long kRefitsPerBuild = 8;

bool empty_box(const std::pair<Vec3, Vec3>& box) { return (box.first.array() > box.second.array()).any(); }

}  // namespace

double verlet_skin(const Model& model) {
  double r_min = 1e300;
  for (double r : model.segments.radius) r_min = std::min(r_min, r);
  // Skin R: measured on the bench bed over 272 steps (settle and press, 2 threads, three
  // paired runs): R / 2 5.5-6.0 s, 3R / 4 5.3-5.6 s, R 4.7-5.3 s, 5R / 4 5.0 s; a larger skin
  // means fewer rebuilds (half as many from R / 2 to R) but more candidate pairs (+37 %).
  return model.segments.size() > 0 ? r_min : 1e-3;
}

/// Bullet's tree over the grown segment boxes (no fattening: gDbvtMargin is not used by a
/// bare btDbvt, leaves hold exactly the boxes inserted).
///
/// Bullet allocates every node on its own; after a few rebuilds the allocator hands them out
/// scattered over memory, and the pair search (`collideTT`, latency-bound on loading node
/// boxes) follows pointers across it. So the searched tree is a copy of Bullet's in one array,
/// the two children of a node side by side and every subtree in one run (`compact`); Bullet's
/// own nodes are kept for its next `optimizeTopDown` and given back to it before it frees them.
struct Broadphase::Tree {
  btDbvt segments;
  std::vector<btDbvtVolume> volumes;  // per segment, grown by skin / 2
  std::vector<btDbvtNode*> bullet_leaves;  // per segment: Bullet's leaf
  std::vector<btDbvtNode*> leaves;         // per segment: its leaf in `nodes`
  std::vector<btDbvtNode> nodes;           // the compact copy searched; nodes[0] is the root
  btDbvtNode* bullet_root = nullptr;       // Bullet's root while segments.m_root is the copy
  std::vector<SegmentPair> pair_scratch;   // working memory of the pair sort

  ~Tree() { give_back(); }
  /// Bullet's own nodes back in the btDbvt (before Bullet rebuilds or frees them).
  void give_back() {
    if (bullet_root != nullptr) segments.m_root = bullet_root;
    bullet_root = nullptr;
  }
  /// Copies Bullet's tree into `nodes` (children side by side, depth first) and searches that.
  void compact() {
    nodes.clear();
    bullet_root = segments.m_root;
    if (bullet_root == nullptr) return;
    nodes.reserve(2 * bullet_leaves.size());
    nodes.push_back(*bullet_root);
    nodes[0].parent = nullptr;
    place_children(0);
    segments.m_root = nodes.data();
    for (btDbvtNode& n : nodes)
      if (n.isleaf()) leaves[static_cast<std::size_t>(reinterpret_cast<std::intptr_t>(n.data))] = &n;
  }
  /// Inner boxes recomputed from the leaves' boxes, each the union of its children: children
  /// lie after their parent in `nodes`, so one backward pass sees every child first.
  void refit() {
    for (auto n = nodes.rbegin(); n != nodes.rend(); ++n)
      if (n->isinternal()) Merge(n->childs[0]->volume, n->childs[1]->volume, n->volume);
  }

 private:
  void place_children(std::size_t at) {
    if (nodes[at].isleaf()) return;
    const std::size_t first = nodes.size();
    for (int c = 0; c < 2; ++c) {
      nodes.push_back(*nodes[at].childs[c]);  // reserved: no reallocation
      nodes.back().parent = &nodes[at];
    }
    nodes[at].childs[0] = &nodes[first];
    nodes[at].childs[1] = &nodes[first + 1];
    place_children(first);
    place_children(first + 1);
  }
};

Broadphase::Broadphase(const Model&, std::vector<std::pair<Vec3, Vec3>> link_aabbs_local,
                       double skin)
    : tree_(std::make_unique<Tree>()), link_aabbs_local_(std::move(link_aabbs_local)), skin_(skin) {}

Broadphase::~Broadphase() = default;

bool Broadphase::moved_beyond_skin(const Model& model, const State& state,
                                   const std::vector<Eigen::Isometry3d>& link_poses) const {
  const double limit2 = 0.25 * skin_ * skin_;
  const auto n = static_cast<long>(model.segments.size());
  std::atomic<bool> moved{false};  // set by any thread: the result is their OR
  parallel_for(n, [&](long i) {
    const Vec3 half = state.orientation[i] * Vec3(model.segments.half_length[i], 0, 0);
    if ((state.position[i] - half - end0_at_rebuild_[i]).squaredNorm() > limit2 ||
        (state.position[i] + half - end1_at_rebuild_[i]).squaredNorm() > limit2) {
      moved.store(true, std::memory_order_relaxed);
    }
  });
  if (moved) return true;
  for (std::size_t l = 0; l < link_poses.size(); ++l) {
    const auto& [lo, hi] = link_aabbs_local_[l];
    if (empty_box(link_aabbs_local_[l])) continue;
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
  Tree& tree = *tree_;
  const auto& seg = model.segments;
  const auto n = static_cast<long>(seg.size());
  end0_at_rebuild_.resize(n);
  end1_at_rebuild_.resize(n);
  tree.volumes.resize(n);
  const double grow = 0.5 * skin_;  // each side grows by half the skin: pairs within skin
parallel_for(n, [&](long i) {
    const Vec3 half = state.orientation[i] * Vec3(seg.half_length[i], 0, 0);
    const Vec3 e0 = state.position[i] - half, e1 = state.position[i] + half;
    end0_at_rebuild_[i] = e0;
    end1_at_rebuild_[i] = e1;
    const Vec3 r = Vec3::Constant(seg.radius[i] + grow);
    tree.volumes[i] = btDbvtVolume::FromMM(bt(e0.cwiseMin(e1) - r), bt(e0.cwiseMax(e1) + r));
  });
  // The leaves keep their segment; their boxes are replaced. Every kRefitsPerBuild-th rebuild
  // makes the inner nodes afresh: btDbvt::optimizeTopDown splits at the centre along the
  // longest spread down to kBottomUpLeaves leaves, then merges those bottom-up by smallest
  // joint volume (quadratic in the group). Measured on the 20k bed (1 thread, build + one
  // query per segment): threshold 4: 12 + 51 ms, 16: 8 + 34 ms, 32: 14 + 29 ms, 128:
  // 97 + 25 ms; re-insertion 16 + 40 ms. In between, the same topology is refitted (inner
  // boxes = union of their children, bottom up, ~1 ms): segments move less than skin / 2
  // per rebuild, so neighbours stay neighbours and the tree stays nearly as tight. Any valid
  // tree gives the same pairs; only the search time depends on its quality.
  const bool fresh = tree.bullet_leaves.size() != static_cast<std::size_t>(n);
  if (fresh || rebuilds_ % kRefitsPerBuild == 0) {
    tree.give_back();
    if (fresh) {
      tree.segments.clear();
      tree.bullet_leaves.resize(n);
      tree.leaves.resize(n);
      for (long i = 0; i < n; ++i) {
        tree.bullet_leaves[i] = tree.segments.insert(
            tree.volumes[i], reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
      }
    } else {
      for (long i = 0; i < n; ++i) tree.bullet_leaves[i]->volume = tree.volumes[i];
    }
    tree.segments.optimizeTopDown(kBottomUpLeaves);
    tree.compact();
  } else {
    for (long i = 0; i < n; ++i) tree.leaves[i]->volume = tree.volumes[i];
    tree.refit();
  }

  overlapping_segment_pairs(tree.segments, seg, segment_pairs_, tree.pair_scratch);

  // Machine links against the segment tree; no link-link pairs.
  link_pose_at_rebuild_ = link_poses;
  std::vector<LinkBox> link_boxes;
  for (std::size_t l = 0; l < link_poses.size() && l < link_aabbs_local_.size(); ++l) {
    if (empty_box(link_aabbs_local_[l])) continue;
    auto [lo, hi] = world_aabb(link_poses[l], link_aabbs_local_[l].first, link_aabbs_local_[l].second);
    lo -= Vec3::Constant(grow);
    hi += Vec3::Constant(grow);
    link_boxes.push_back({static_cast<int>(l), btDbvtVolume::FromMM(bt(lo), bt(hi))});
  }
  link_pairs_ = overlapping_link_pairs(tree.segments, link_boxes, n);
  built_ = true;
  ++rebuilds_;
}

}  // namespace stemsim
