#include "sim/broadphase.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "core/parallel.hpp"

namespace stemsim {

static_assert(sizeof(btScalar) == 8, "stemsim needs Bullet's double-precision build (bullet-float64)");

namespace {

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

/// Collects the segment ids (leaf data) of the leaves a query volume overlaps (links).
struct LeafCollector : btDbvt::ICollide {
  std::vector<int>* hits = nullptr;
  void Process(const btDbvtNode* leaf) override {
    hits->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(leaf->data)));
  }
};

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

/// Inner boxes recomputed bottom up from the leaves' boxes: each the union of its children.
void refit(btDbvtNode* node) {
  if (node->isleaf()) return;
  refit(node->childs[0]);
  refit(node->childs[1]);
  Merge(node->childs[0]->volume, node->childs[1]->volume, node->volume);
}

/// The leaf pairs of one collideTT call: segment ids, smaller first, neighbouring segments of
/// a stem dropped (they are joined, not in contact).
struct PairCollector : btDbvt::ICollide {
  const SegmentParams* segments = nullptr;
  std::vector<SegmentPair>* out = nullptr;
  void Process(const btDbvtNode* x, const btDbvtNode* y) override {
    int a = static_cast<int>(reinterpret_cast<std::intptr_t>(x->data));
    int b = static_cast<int>(reinterpret_cast<std::intptr_t>(y->data));
    if (a > b) std::swap(a, b);
    if (segments->stem[a] == segments->stem[b] &&
        std::abs(segments->index_in_stem[a] - segments->index_in_stem[b]) <= 1)
      return;
    out->push_back({a, b});
  }
};

/// A piece of the tree's self-overlap search: the pairs within one subtree (first == second)
/// or between two disjoint subtrees.
struct NodePair {
  const btDbvtNode* first;
  const btDbvtNode* second;
};

void cross_tasks(const btDbvtNode* x, const btDbvtNode* y, int depth, std::vector<NodePair>& tasks) {
  if (!Intersect(x->volume, y->volume)) return;
  if (depth == 0 || (x->isleaf() && y->isleaf())) {
    tasks.push_back({x, y});
    return;
  }
  // Split the larger internal one.
  const bool split_x = x->isinternal() &&
                       (y->isleaf() || x->volume.Lengths().length2() >= y->volume.Lengths().length2());
  if (split_x) {
    cross_tasks(x->childs[0], y, depth - 1, tasks);
    cross_tasks(x->childs[1], y, depth - 1, tasks);
  } else {
    cross_tasks(x, y->childs[0], depth - 1, tasks);
    cross_tasks(x, y->childs[1], depth - 1, tasks);
  }
}

/// Self-overlap within `node` cut into tasks `depth` levels down: the pairs of a subtree are
/// those of its two children plus those between them.
void self_tasks(const btDbvtNode* node, int depth, std::vector<NodePair>& tasks) {
  if (depth == 0 || node->isleaf()) {
    tasks.push_back({node, node});
    return;
  }
  self_tasks(node->childs[0], depth - 1, tasks);
  self_tasks(node->childs[1], depth - 1, tasks);
  cross_tasks(node->childs[0], node->childs[1], depth - 1, tasks);
}

/// Levels of the tree cut into parallel tasks: 2^7 subtrees, enough to balance 2-8 threads.
constexpr int kTaskDepth = 7;

/// All overlapping pairs of leaves, sorted by (a, b): Bullet's simultaneous descent of the
/// tree against itself (btDbvt::collideTT, one leaf pair once), cut into tasks that run in
/// parallel (collideTT keeps its stack on the call's own stack frame: concurrent calls only read
/// the tree), then a counting sort by a. The result does not depend on the thread count.
std::vector<SegmentPair> overlapping_segment_pairs(btDbvt& tree, const SegmentParams& seg) {
  const auto n = static_cast<long>(seg.size());
  std::vector<NodePair> tasks;
  if (tree.m_root != nullptr) self_tasks(tree.m_root, n >= kParallelMinItems ? kTaskDepth : 0, tasks);
  const auto task_count = static_cast<long>(tasks.size());
  const int threads = n >= kParallelMinItems ? omp_get_max_threads() : 1;
  std::vector<std::vector<SegmentPair>> found(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads) if(threads > 1)
  {
    // A vector of this thread's own (pushing into found[t] directly would write the vector
    // headers, adjacent in `found`, from both threads: false sharing, measured slower than
    // one thread).
    std::vector<SegmentPair> mine;
    PairCollector collect;
    collect.segments = &seg;
    collect.out = &mine;
#pragma omp for schedule(dynamic, 1)
    for (long t = 0; t < task_count; ++t)
      tree.collideTT(tasks[t].first, tasks[t].second, collect);
    found[static_cast<std::size_t>(omp_get_thread_num())] = std::move(mine);
  }
  // Counting sort by a, then each a's few partners by b.
  std::vector<long> start(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& list : found)
    for (const SegmentPair& p : list) ++start[p.a + 1];
  for (long i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<SegmentPair> pairs(static_cast<std::size_t>(start[n]));
  {
    std::vector<long> fill(start.begin(), start.end() - 1);
    for (const auto& list : found)
      for (const SegmentPair& p : list) pairs[fill[p.a]++] = p;
  }
#pragma omp parallel for schedule(static) num_threads(threads) if(threads > 1)
  for (long a = 0; a < n; ++a) {
    std::sort(pairs.begin() + start[a], pairs.begin() + start[a + 1],
              [](const SegmentPair& x, const SegmentPair& y) { return x.b < y.b; });
  }
  return pairs;
}

/// The subtree roots `depth` levels below `node` (leaves above that depth stand for
/// themselves), left to right.
void subtrees(const btDbvtNode* node, int depth, std::vector<const btDbvtNode*>& out) {
  if (depth == 0 || node->isleaf()) {
    out.push_back(node);
    return;
  }
  subtrees(node->childs[0], depth - 1, out);
  subtrees(node->childs[1], depth - 1, out);
}

struct LinkBox {
  int link;
  btDbvtVolume volume;  // world frame, grown by skin / 2
};

/// Every (segment, link) pair whose boxes overlap, sorted by (segment, link): each link box
/// against the tree (btDbvt::collideTVNoStackAlloc, read-only), one task per link and subtree
/// of the top kTaskDepth levels, in parallel.
std::vector<SegmentLinkPair> overlapping_link_pairs(const btDbvt& tree, const std::vector<LinkBox>& links,
                                                    long segments) {
  std::vector<SegmentLinkPair> pairs;
  if (tree.m_root == nullptr || links.empty()) return pairs;
  std::vector<const btDbvtNode*> roots;
  subtrees(tree.m_root, segments >= kParallelMinItems ? kTaskDepth : 0, roots);
  std::vector<int> task_link;  // per task: index in `links`, and its subtree
  std::vector<const btDbvtNode*> task_root;
  for (std::size_t l = 0; l < links.size(); ++l) {
    for (const btDbvtNode* r : roots) {
      if (!Intersect(r->volume, links[l].volume)) continue;
      task_root.push_back(r);
      task_link.push_back(static_cast<int>(l));
    }
  }
  const auto task_count = static_cast<long>(task_root.size());
  const int threads = segments >= kParallelMinItems ? omp_get_max_threads() : 1;
  std::vector<std::vector<SegmentLinkPair>> found(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads) if(threads > 1)
  {
    std::vector<SegmentLinkPair> mine;  // this thread's own (see overlapping_segment_pairs)
    std::vector<int> hits;
    btNodeStack stack;
    LeafCollector collect;
    collect.hits = &hits;
#pragma omp for schedule(dynamic, 1)
    for (long t = 0; t < task_count; ++t) {
      hits.clear();
      const LinkBox& box = links[static_cast<std::size_t>(task_link[t])];
      tree.collideTVNoStackAlloc(task_root[t], box.volume, stack, collect);
      for (const int s : hits) mine.push_back({s, box.link});
    }
    found[static_cast<std::size_t>(omp_get_thread_num())] = std::move(mine);
  }
  for (const auto& list : found) pairs.insert(pairs.end(), list.begin(), list.end());
  std::sort(pairs.begin(), pairs.end(), [](const SegmentLinkPair& x, const SegmentLinkPair& y) {
    return x.segment != y.segment ? x.segment < y.segment : x.link < y.link;
  });
  return pairs;
}

bool empty_box(const std::pair<Vec3, Vec3>& box) { return (box.first.array() > box.second.array()).any(); }

}  // namespace

double verlet_skin(const Model& model) {
  double r_min = 1e300;
  for (double r : model.segments.radius) r_min = std::min(r_min, r);
  return model.segments.size() > 0 ? 0.5 * r_min : 1e-3;
}

/// Bullet's tree over the grown segment boxes (no fattening: gDbvtMargin is not used by a
/// bare btDbvt, leaves hold exactly the boxes inserted).
struct Broadphase::Tree {
  btDbvt segments;
  std::vector<btDbvtVolume> volumes;  // per segment, grown by skin / 2
  std::vector<btDbvtNode*> leaves;     // per segment
};

Broadphase::Broadphase(const Model&, std::vector<std::pair<Vec3, Vec3>> link_aabbs_local,
                       double skin)
    : tree_(std::make_unique<Tree>()), link_aabbs_local_(std::move(link_aabbs_local)), skin_(skin) {}

Broadphase::~Broadphase() = default;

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
#pragma omp parallel for schedule(static) if(n >= kParallelMinItems)
  for (long i = 0; i < n; ++i) {
    const Vec3 half = state.orientation[i] * Vec3(seg.half_length[i], 0, 0);
    const Vec3 e0 = state.position[i] - half, e1 = state.position[i] + half;
    end0_at_rebuild_[i] = e0;
    end1_at_rebuild_[i] = e1;
    const Vec3 r = Vec3::Constant(seg.radius[i] + grow);
    tree.volumes[i] = btDbvtVolume::FromMM(bt(e0.cwiseMin(e1) - r), bt(e0.cwiseMax(e1) + r));
  }
  // The leaves keep their segment; their boxes are replaced. Every kRefitsPerBuild-th rebuild
  // makes the inner nodes afresh: btDbvt::optimizeTopDown splits at the centre along the
  // longest spread down to kBottomUpLeaves leaves, then merges those bottom-up by smallest
  // joint volume (quadratic in the group). Measured on the 20k bed (1 thread, build + one
  // query per segment): threshold 4: 12 + 51 ms, 16: 8 + 34 ms, 32: 14 + 29 ms, 128:
  // 97 + 25 ms; re-insertion 16 + 40 ms. In between, the same topology is refitted (inner
  // boxes = union of their children, bottom up, ~1 ms): segments move less than skin / 2
  // per rebuild, so neighbours stay neighbours and the tree stays nearly as tight. Any valid
  // tree gives the same pairs; only the search time depends on its quality.
  const bool fresh = tree.leaves.size() != static_cast<std::size_t>(n);
  if (fresh) {
    tree.segments.clear();
    tree.leaves.resize(n);
    for (long i = 0; i < n; ++i) {
      tree.leaves[i] = tree.segments.insert(tree.volumes[i],
                                            reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    }
  } else {
    for (long i = 0; i < n; ++i) tree.leaves[i]->volume = tree.volumes[i];
  }
  if (fresh || rebuilds_ % kRefitsPerBuild == 0) {
    tree.segments.optimizeTopDown(kBottomUpLeaves);
  } else if (tree.segments.m_root != nullptr) {
    refit(tree.segments.m_root);
  }

  segment_pairs_ = overlapping_segment_pairs(tree.segments, seg);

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
