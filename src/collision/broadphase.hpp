#pragma once
// Candidate contact pairs from Bullet's dynamic AABB tree (btDbvt, double build), with a
// Verlet skin: AABBs are grown by `skin` and the pair list is rebuilt only when a segment or a
// machine link has moved by more than skin / 2 since the last rebuild, so every pair that can
// touch before then is already listed (dependency-notes.md: margins set for the stem scale,
// neighbouring segments excluded, no link-link pairs).
//
// A rebuild refits the tree to the grown segment boxes (a fresh top-down build every few
// rebuilds) and finds all overlapping leaf pairs by Bullet's simultaneous descent of the tree
// against itself (btDbvt::collideTT), cut into subtree tasks run in parallel; machine links
// query the tree with their boxes. Bullet's btDbvtBroadphase would do the same search but
// keeps the pairs in a hashed pair cache, updated one pair at a time and serially: on a
// 20,000-segment bed that cache was ~90 % of a rebuild (bench/README.md).
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

struct SegmentPair {
  int a, b;  // segment ids, a < b
};
struct SegmentLinkPair {
  int segment, link;
};

/// The Verlet skin of a model (m): the smallest segment radius. Pairs are re-found when
/// anything moved by half of it, so it bounds the motion between rebuilds to R / 2.
double verlet_skin(const Model& model);

class Broadphase {
 public:
  /// `link_aabbs_local`: per machine link its mesh AABB in the link frame (lo, hi), or an empty
  /// box (lo > hi) for links without geometry.
  Broadphase(const Model& model, std::vector<std::pair<Vec3, Vec3>> link_aabbs_local,
             double skin);
  ~Broadphase();
  Broadphase(const Broadphase&) = delete;
  Broadphase& operator=(const Broadphase&) = delete;

  /// Rebuilds the pair lists when anything moved more than skin / 2; returns true if it did.
  bool update(const Model& model, const State& state,
              const std::vector<Eigen::Isometry3d>& link_poses);

  /// Candidate pairs sorted by (a, b) and (segment, link): the same lists for any thread count.
  const std::vector<SegmentPair>& segment_pairs() const { return segment_pairs_; }
  const std::vector<SegmentLinkPair>& link_pairs() const { return link_pairs_; }
  double skin() const { return skin_; }
  long rebuilds() const { return rebuilds_; }

 private:
  struct Tree;
  void rebuild(const Model& model, const State& state,
               const std::vector<Eigen::Isometry3d>& link_poses);
  bool moved_beyond_skin(const Model& model, const State& state,
                         const std::vector<Eigen::Isometry3d>& link_poses) const;

  std::unique_ptr<Tree> tree_;
  std::vector<std::pair<Vec3, Vec3>> link_aabbs_local_;
  double skin_;  // m
  std::vector<SegmentPair> segment_pairs_;
  std::vector<SegmentLinkPair> link_pairs_;
  std::vector<Vec3> end0_at_rebuild_, end1_at_rebuild_;      // m, segment axis ends
  std::vector<Eigen::Isometry3d> link_pose_at_rebuild_;
  bool built_ = false;
  long rebuilds_ = 0;
};

}  // namespace stemsim
