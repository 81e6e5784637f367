#pragma once
// Static bounding-volume hierarchy over a fixed set of boxes (e.g. a mesh's triangles in its
// local frame). Built once by median splits; queried for all boxes overlapping a query box.
#include <span>
#include <vector>

#include "geometry/aabb.hpp"

namespace stemsim {

class AabbTree {
 public:
  AabbTree() = default;
  explicit AabbTree(std::span<const Aabb> boxes);

  /// Appends the indices of all boxes that overlap (or touch) `query`, in no particular order.
  void query(const Aabb& query, std::vector<int>& out) const;

  int box_count() const { return static_cast<int>(order_.size()); }

 private:
  struct Node {
    Aabb box;        // m, bounds of everything below
    int left = -1;   // child node index; -1 for a leaf
    int right = -1;  // child node index
    int first = 0;   // leaf: first position in order_
    int count = 0;   // leaf: number of boxes
  };
  int build(std::span<const Aabb> boxes, int first, int count);

  std::vector<Node> nodes_;
  std::vector<int> order_;        // box indices, grouped by leaf
  std::vector<Aabb> leaf_boxes_;  // boxes in order_ order, for the leaf tests
};

}  // namespace stemsim
