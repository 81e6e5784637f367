#pragma once
// Welded triangle mesh in its local frame with the signed-distance query used for every
// mesh contact (physics.md §2 "Contact geometry": mesh contacts are de-duplicated).
//
// The sign comes from the angle-weighted pseudo-normal of the closest feature (Bærentzen &
// Aanæs 2005, "Signed distance computation using the angle weighted pseudonormal", IEEE TVCG
// 11(3)): face normal, edge pseudo-normal n1 + n2 (normalised), or vertex pseudo-normal
// sum_i alpha_i n_i (normalised; alpha_i = incident angle of face i at the vertex).
// One closest feature, no sum over triangles: a point over a flat plate gets the same
// distance and normal whether the plate has 2 or 2000 triangles, and whether an edge or a
// vertex lies under it.
#include <array>
#include <span>
#include <vector>

#include "core/vec.hpp"
#include "geometry/aabb.hpp"
#include "geometry/aabb_tree.hpp"
#include "geometry/triangle_feature.hpp"

namespace stemsim {

struct MeshPointQuery {
  double signed_distance;   // m, > 0 outside (the side the face normals point to)
  Vec3 point;               // m, local frame: closest point on the mesh
  Vec3 normal;              // unit, local frame: outward; the direction to push the query point
                            // out (= (query - point)/|.| outside, (point - query)/|.| inside;
                            // the feature's pseudo-normal when the query is on the surface)
  int triangle;             // index of the triangle holding `point`; -1 if no candidate
  TriangleFeature feature;  // feature of that triangle `point` lies on
};

/// An undirected edge of the mesh with the faces that use it.
struct MeshEdge {
  std::array<int, 2> vertices;  // vertex indices, ascending
  std::array<int, 2> faces;     // first two faces using the edge; faces[1] = -1 at a border
  int face_count;               // 1 at a border, 2 if manifold, > 2 if non-manifold
};

class TriangleMesh {
 public:
  /// vertices: m, local frame, welded (shared by neighbouring triangles, or there is no
  /// adjacency). triangles: vertex indices, counter-clockwise seen from outside (right-hand
  /// winding: normal = (v1 - v0) x (v2 - v0)). Throws std::invalid_argument on an index out of
  /// range or a triangle repeating a vertex index.
  TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  int vertex_count() const { return static_cast<int>(vertices_.size()); }
  int triangle_count() const { return static_cast<int>(triangles_.size()); }
  int edge_count() const { return static_cast<int>(edges_.size()); }

  /// Unit face normal; zero for a degenerate (zero-area) triangle, which queries skip.
  const Vec3& face_normal(int triangle) const { return face_normals_[triangle]; }
  bool is_degenerate(int triangle) const { return face_normals_[triangle].isZero(0.0); }
  /// Unit angle-weighted vertex pseudo-normal (zero for a vertex no valid triangle uses).
  const Vec3& vertex_pseudo_normal(int vertex) const { return vertex_normals_[vertex]; }
  /// Edge k of a triangle (vertices k, (k+1)%3) as an index into edges().
  int edge_of(int triangle, int k) const { return triangle_edges_[triangle][k]; }
  const MeshEdge& edge(int edge) const { return edges_[edge]; }
  /// Unit edge pseudo-normal (sum of the adjacent face normals, normalised; the face normal at
  /// a border). Zero if the two faces are exactly opposite (a zero-thickness fin).
  const Vec3& edge_pseudo_normal(int edge) const { return edge_normals_[edge]; }
  /// Pseudo-normal of a feature of a triangle (face normal, edge or vertex pseudo-normal).
  const Vec3& feature_pseudo_normal(int triangle, TriangleFeature feature) const;

  /// Every edge has exactly two faces (a watertight surface).
  bool is_closed() const { return border_edges_ == 0 && non_manifold_edges_ == 0; }
  int border_edge_count() const { return border_edges_; }
  int non_manifold_edge_count() const { return non_manifold_edges_; }
  /// Manifold edges whose two faces run it in the same direction (flipped winding).
  int inconsistent_edge_count() const { return inconsistent_edges_; }

  const Aabb& local_aabb() const { return aabb_; }  // m, local frame
  const Aabb& triangle_aabb(int triangle) const { return triangle_aabbs_[triangle]; }

  /// Minimum unsigned distance over the candidate triangles, signed by the pseudo-normal of
  /// the closest feature (for open meshes too). No candidates: +infinity, triangle = -1.
  MeshPointQuery closest_on_mesh(const Vec3& point_local,
                                 std::span<const int> candidate_triangles) const;
  /// Same over all triangles (tests, tools; use candidates from triangles_overlapping in
  /// loops).
  MeshPointQuery closest_on_mesh(const Vec3& point_local) const;

  /// Triangles whose bounding box overlaps (or touches) the box [lo, hi] (m, local frame), in
  /// ascending index order.
  std::vector<int> triangles_overlapping(const Vec3& lo, const Vec3& hi) const;
  /// Same, into `out` (cleared first), so a caller can reuse its buffer.
  void triangles_overlapping(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const;

 private:
  void compute_face_normals();
  void build_edges();
  void compute_pseudo_normals();

  std::vector<Vec3> vertices_;  // m, local
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Vec3> face_normals_;    // unit or zero
  std::vector<Vec3> vertex_normals_;  // unit or zero
  std::vector<MeshEdge> edges_;
  std::vector<Vec3> edge_normals_;                  // unit or zero
  std::vector<std::array<int, 3>> triangle_edges_;  // edge index of edge k of each triangle
  std::vector<Aabb> triangle_aabbs_;                // m, local
  Aabb aabb_;                                       // m, local
  AabbTree tree_;
  double surface_tolerance_ = 0.0;  // m, "on the surface" below this distance
  int border_edges_ = 0;
  int non_manifold_edges_ = 0;
  int inconsistent_edges_ = 0;
};

}  // namespace stemsim
