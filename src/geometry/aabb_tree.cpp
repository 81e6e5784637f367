#include "geometry/aabb_tree.hpp"

#include <algorithm>
#include <numeric>

namespace stemsim {

namespace {
constexpr int kLeafSize = 4;
}

AabbTree::AabbTree(std::span<const Aabb> boxes) : order_(boxes.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  if (!boxes.empty()) {
    nodes_.reserve(2 * boxes.size() / kLeafSize + 2);
    build(boxes, 0, static_cast<int>(boxes.size()));
  }
  leaf_boxes_.reserve(order_.size());
  for (const int i : order_) leaf_boxes_.push_back(boxes[i]);
}

int AabbTree::build(std::span<const Aabb> boxes, int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb bounds;
  Aabb centers;
  for (int i = first; i < first + count; ++i) {
    bounds.grow(boxes[order_[i]]);
    centers.grow(boxes[order_[i]].center());
  }
  nodes_[index].box = bounds;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split along the longest axis of the box centres.
  int axis = 0;
  centers.extent().maxCoeff(&axis);
  const int half = count / 2;
  auto begin = order_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [&](int i, int j) {
    const double ci = boxes[i].lo[axis] + boxes[i].hi[axis];
    const double cj = boxes[j].lo[axis] + boxes[j].hi[axis];
    return ci < cj || (ci == cj && i < j);
  });
  const int left = build(boxes, first, half);
  const int right = build(boxes, first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void AabbTree::query(const Aabb& query, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  int stack[64];  // depth <= log2(n / kLeafSize) + 1 for median splits
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.overlaps(query)) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        if (leaf_boxes_[i].overlaps(query)) out.push_back(order_[i]);
      }
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
}

}  // namespace stemsim
