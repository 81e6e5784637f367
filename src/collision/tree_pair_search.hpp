#pragma once
// Overlapping boxes in Bullet's dynamic AABB tree (btDbvt) whose leaves are stem segments
// (leaf data = segment id), found in parallel: the tree is cut into subtree tasks a few levels
// down, each task runs one of Bullet's read-only traversals, and the results are sorted, so
// the lists do not depend on the thread count.
#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include <vector>

#include "collision/broadphase.hpp"
#include "model/model.hpp"

namespace stemsim {

/// All overlapping pairs of leaves, sorted by (a, b), neighbouring segments of a stem dropped:
/// Bullet's simultaneous descent of the tree against itself (btDbvt::collideTT, each leaf pair
/// once), cut into tasks (the pairs within a subtree, or between two), then counting sorts by
/// b and by a. collideTT keeps its stack on the call's own frame: concurrent calls only read the tree.
/// Writes into `pairs` (replacing its contents, keeping its memory); `scratch` is working
/// memory kept by the caller between calls.
void overlapping_segment_pairs(btDbvt& tree, const SegmentParams& segments,
                               std::vector<SegmentPair>& pairs, std::vector<SegmentPair>& scratch);

/// A machine link's box in the world frame.
struct LinkBox {
  int link;
  btDbvtVolume volume;  // m, grown by the broadphase's margin
};

/// Every (segment, link) pair whose boxes overlap, sorted by (segment, link): each link box
/// against the tree (btDbvt::collideTVNoStackAlloc), one task per link and subtree.
/// `segments`: the leaf count (small trees run as one task).
std::vector<SegmentLinkPair> overlapping_link_pairs(const btDbvt& tree, const std::vector<LinkBox>& links,
                                                    long segments);

}  // namespace stemsim
