#pragma once
// Candidate contact pairs from Bullet's dynamic AABB tree (btDbvtBroadphase, double build),
// with a Verlet skin: AABBs are grown by `skin` and the pair list is rebuilt only when a
// segment or a machine link has moved by more than skin / 2 since the last rebuild, so every
// pair that can touch before then is already listed (dependency-notes.md: margins set for the
// stem scale, neighbouring segments excluded, no link-link pairs).
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "sim/model.hpp"
#include "sim/state.hpp"

namespace stemsim {

struct SegmentPair {
  int a, b;  // segment ids, a < b
};
struct SegmentLinkPair {
  int segment, link;
};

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

  /// Sorted candidate pairs (deterministic order).
  const std::vector<SegmentPair>& segment_pairs() const { return segment_pairs_; }
  const std::vector<SegmentLinkPair>& link_pairs() const { return link_pairs_; }
  double skin() const { return skin_; }
  long rebuilds() const { return rebuilds_; }

 private:
  struct Bullet;
  void rebuild(const Model& model, const State& state,
               const std::vector<Eigen::Isometry3d>& link_poses);
  bool moved_beyond_skin(const Model& model, const State& state,
                         const std::vector<Eigen::Isometry3d>& link_poses) const;

  std::unique_ptr<Bullet> bullet_;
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
