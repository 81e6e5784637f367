#include "collision/tree_pair_search.hpp"

#include <algorithm>
#include <cstdint>

#include "core/parallel.hpp"

namespace stemsim {

namespace {

/// Collects the segment ids (leaf data) of the leaves a query volume overlaps (links).
struct LeafCollector : btDbvt::ICollide {
  std::vector<int>* hits = nullptr;
  void Process(const btDbvtNode* leaf) override {
    hits->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(leaf->data)));
  }
};

/// The leaf pairs of one collideTT call: segment ids, smaller first, neighbouring segments of
/// a stem dropped (they are joined, not in contact).
struct PairCollector : btDbvt::ICollide {
  const SegmentParams* segments = nullptr;
  std::vector<SegmentPair>* out = nullptr;
  void Process(const btDbvtNode* x, const btDbvtNode* y) override {
    int a = static_cast<int>(reinterpret_cast<std::intptr_t>(x->data));
    int b = static_cast<int>(reinterpret_cast<std::intptr_t>(y->data));
    if (a > b) std::swap(a, b);
    // A stem's segments have consecutive ids (stem_builder), so its neighbours are a, a + 1:
    // only those pairs read the stem ids.
    if (b == a + 1 && segments->stem[a] == segments->stem[b]) return;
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

}  // namespace

void overlapping_segment_pairs(btDbvt& tree, const SegmentParams& seg,
                               std::vector<SegmentPair>& pairs, std::vector<SegmentPair>& scratch) {
  const auto n = static_cast<long>(seg.size());
  std::vector<NodePair> tasks;
  if (tree.m_root != nullptr) self_tasks(tree.m_root, n >= kParallelMinItems ? kTaskDepth : 0, tasks);
  const auto task_count = static_cast<long>(tasks.size());
  const int threads = n >= kParallelMinItems ? omp_get_max_threads() : 1;
  static const std::vector<SegmentPair> kNone;  // for threads the runtime did not start
  std::vector<const std::vector<SegmentPair>*> found(static_cast<std::size_t>(threads), &kNone);
  parallel_region(threads, [&] {
    // A vector of this thread's own, kept from call to call (no fresh memory per rebuild;
    // pushing into one shared array of vectors would write their headers, adjacent, from
    // both threads: false sharing, measured slower than one thread).
    thread_local std::vector<SegmentPair> mine;
    mine.clear();
    PairCollector collect;
    collect.segments = &seg;
    collect.out = &mine;
#pragma omp for schedule(dynamic, 1)
    for (long t = 0; t < task_count; ++t)
      tree.collideTT(tasks[t].first, tasks[t].second, collect);
    found[static_cast<std::size_t>(omp_get_thread_num())] = &mine;
    });
  // Sorted by (a, b) in two stable counting sorts (least significant key first): by b into
  // `scratch`, then by a, each thread taking a contiguous block of `scratch` so the order by b
  // stays inside each a. The pairs are unique, so the result does not depend on which thread
  // found which.
  std::vector<long> start;
  bucket_by_key(
      n, threads,
      [&](int t, auto&& put) {
        for (const SegmentPair& p : *found[static_cast<std::size_t>(t)]) put(p.b, p);
      },
      start, scratch);
  const auto total = static_cast<long>(scratch.size());
  bucket_by_key(
      n, threads,
      [&](int t, auto&& put) {
        const auto [first, last] = thread_block(total, threads, t);
        for (long k = first; k < last; ++k) put(scratch[k].a, scratch[k]);
      },
      start, pairs);
}

std::vector<SegmentLinkPair> overlapping_link_pairs(const btDbvt& tree, const std::vector<LinkBox>& links,
                                                    long segments) {
  std::vector<SegmentLinkPair> pairs;
  if (tree.m_root == nullptr || links.empty()) return pairs;
  std::vector<const btDbvtNode*> roots;
  subtrees(tree.m_root, segments >= kParallelMinItems ? kTaskDepth : 0, roots);
  struct Task {
    const btDbvtNode* subtree;
    const LinkBox* box;
  };
  std::vector<Task> tasks;
  for (const LinkBox& box : links)
    for (const btDbvtNode* r : roots)
      if (Intersect(r->volume, box.volume)) tasks.push_back({r, &box});
  const auto task_count = static_cast<long>(tasks.size());
  const int threads = segments >= kParallelMinItems ? omp_get_max_threads() : 1;
  std::vector<std::vector<SegmentLinkPair>> found(static_cast<std::size_t>(threads));
  parallel_region(threads, [&] {
    std::vector<SegmentLinkPair> mine;  // this thread's own (see overlapping_segment_pairs)
    std::vector<int> hits;
    btNodeStack stack;
    LeafCollector collect;
    collect.hits = &hits;
#pragma omp for schedule(dynamic, 1)
    for (long t = 0; t < task_count; ++t) {
      hits.clear();
      tree.collideTVNoStackAlloc(tasks[t].subtree, tasks[t].box->volume, stack, collect);
      for (const int s : hits) mine.push_back({s, tasks[t].box->link});
    }
    found[static_cast<std::size_t>(omp_get_thread_num())] = std::move(mine);
    });
  for (const auto& list : found) pairs.insert(pairs.end(), list.begin(), list.end());
  std::sort(pairs.begin(), pairs.end(), [](const SegmentLinkPair& x, const SegmentLinkPair& y) {
    return x.segment != y.segment ? x.segment < y.segment : x.link < y.link;
  });
  return pairs;
}

}  // namespace stemsim
