#include "geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/point_triangle.hpp"

namespace stemsim {

namespace {

// Normalised, or zero when the vector is exactly zero (opposite normals, unused vertex).
Vec3 normalized_or_zero(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : Vec3::Zero();
}

// Relative size below which a query point counts as on the surface. Closest points carry a
// rounding error of ~1e-16 of the coordinates, so (query - closest)/distance is only a good
// direction well above that; below it the feature's pseudo-normal is the answer.
constexpr double kSurfaceTolerance = 1e-10;  // of the mesh's bounding-box diagonal

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  const int nv = vertex_count();
  for (int t = 0; t < triangle_count(); ++t) {
    const auto& tri = triangles_[t];
    for (const int v : tri) {
      if (v < 0 || v >= nv) {
        throw std::invalid_argument("TriangleMesh: triangle " + std::to_string(t) +
                                    " has vertex index " + std::to_string(v) + ", expected 0.." +
                                    std::to_string(nv - 1));
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      throw std::invalid_argument("TriangleMesh: triangle " + std::to_string(t) +
                                  " repeats a vertex index");
    }
  }
  compute_face_normals();
  build_edges();
  compute_pseudo_normals();
  tree_ = AabbTree(triangle_aabbs_);
  surface_tolerance_ = aabb_.is_empty() ? 0.0 : kSurfaceTolerance * aabb_.extent().norm();
}

void TriangleMesh::compute_face_normals() {
  face_normals_.resize(triangles_.size());
  triangle_aabbs_.resize(triangles_.size());
  for (int t = 0; t < triangle_count(); ++t) {
    const Vec3& a = vertices_[triangles_[t][0]];
    const Vec3& b = vertices_[triangles_[t][1]];
    const Vec3& c = vertices_[triangles_[t][2]];
    // Right-hand winding; degenerate triangles get a zero normal and are skipped by queries.
    face_normals_[t] =
        is_degenerate_triangle(a, b, c) ? Vec3::Zero() : (b - a).cross(c - a).normalized();
    Aabb box;
    box.grow(a);
    box.grow(b);
    box.grow(c);
    triangle_aabbs_[t] = box;
    aabb_.grow(box);
  }
}

void TriangleMesh::build_edges() {
  // Sort the 3 n directed half-edges by their undirected key; equal keys form one edge.
  struct HalfEdge {
    std::uint64_t key;
    int triangle;
    int k;
    bool forward;  // runs from the smaller to the larger vertex index
  };
  std::vector<HalfEdge> half_edges;
  half_edges.reserve(3 * triangles_.size());
  for (int t = 0; t < triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int from = triangles_[t][k];
      const int to = triangles_[t][(k + 1) % 3];
      const auto lo = static_cast<std::uint64_t>(std::min(from, to));
      const auto hi = static_cast<std::uint64_t>(std::max(from, to));
      half_edges.push_back({(lo << 32) | hi, t, k, from < to});
    }
  }
  std::sort(half_edges.begin(), half_edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key < y.key || (x.key == y.key && x.triangle < y.triangle) ||
           (x.key == y.key && x.triangle == y.triangle && x.k < y.k);
  });

  triangle_edges_.assign(triangles_.size(), {-1, -1, -1});
  edge_normals_.clear();
  for (std::size_t i = 0; i < half_edges.size();) {
    std::size_t j = i;
    Vec3 normal_sum = Vec3::Zero();
    const int id = edge_count();
    MeshEdge edge{{static_cast<int>(half_edges[i].key >> 32),
                   static_cast<int>(half_edges[i].key & 0xffffffffu)},
                  {half_edges[i].triangle, -1},
                  0};
    for (; j < half_edges.size() && half_edges[j].key == half_edges[i].key; ++j) {
      triangle_edges_[half_edges[j].triangle][half_edges[j].k] = id;
      normal_sum += face_normals_[half_edges[j].triangle];
      if (j == i + 1) edge.faces[1] = half_edges[j].triangle;
    }
    edge.face_count = static_cast<int>(j - i);
    if (edge.face_count == 1) ++border_edges_;
    if (edge.face_count > 2) ++non_manifold_edges_;
    if (edge.face_count == 2 && half_edges[i].forward == half_edges[i + 1].forward) {
      ++inconsistent_edges_;
    }
    edges_.push_back(edge);
    // Bærentzen & Aanæs 2005: edge pseudo-normal = n1 + n2 (both incident angles are pi).
    edge_normals_.push_back(normalized_or_zero(normal_sum));
    i = j;
  }
}

void TriangleMesh::compute_pseudo_normals() {
  // Bærentzen & Aanæs 2005 Eq. (3): n_v = sum_i alpha_i n_i, alpha_i = angle of face i at v.
  std::vector<Vec3> sums(vertices_.size(), Vec3::Zero());
  for (int t = 0; t < triangle_count(); ++t) {
    if (is_degenerate(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = vertices_[triangles_[t][k]];
      const Vec3 e1 = vertices_[triangles_[t][(k + 1) % 3]] - v;
      const Vec3 e2 = vertices_[triangles_[t][(k + 2) % 3]] - v;
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      sums[triangles_[t][k]] += angle * face_normals_[t];
    }
  }
  vertex_normals_.resize(vertices_.size());
  for (std::size_t v = 0; v < vertices_.size(); ++v)
    vertex_normals_[v] = normalized_or_zero(sums[v]);
}

const Vec3& TriangleMesh::feature_pseudo_normal(int triangle, TriangleFeature feature) const {
  if (feature == TriangleFeature::Face) return face_normals_[triangle];
  const int k = feature_index(feature);
  if (is_edge(feature)) return edge_normals_[triangle_edges_[triangle][k]];
  return vertex_normals_[triangles_[triangle][k]];
}

MeshPointQuery TriangleMesh::closest_on_mesh(const Vec3& p,
                                             std::span<const int> candidate_triangles) const {
  MeshPointQuery q{std::numeric_limits<double>::infinity(), p, Vec3::Zero(), -1,
                   TriangleFeature::Face};
  double best = std::numeric_limits<double>::infinity();
  for (const int t : candidate_triangles) {
    if (is_degenerate(t)) continue;
    const auto& tri = triangles_[t];
    // The distance to a triangle is at least the distance to its plane: skip triangles that
    // cannot beat (or tie) the best so far. On a flat plate this leaves one full test.
    const double plane = std::abs(face_normals_[t].dot(p - vertices_[tri[0]]));
    if (plane >= best) continue;
    const PointTriangleClosest r =
        closest_point_proper_triangle(p, vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]);
    if (r.distance < best) {
      best = r.distance;
      q.point = r.point;
      q.triangle = t;
      q.feature = r.feature;
    }
  }
  if (q.triangle < 0) return q;

  // Sign from the pseudo-normal of the one closest feature (Bærentzen & Aanæs 2005, Thm. 1).
  const Vec3& pseudo = feature_pseudo_normal(q.triangle, q.feature);
  const Vec3 diff = p - q.point;
  const double sign = diff.dot(pseudo) >= 0.0 ? 1.0 : -1.0;
  q.signed_distance = sign * best;
  if (best <= surface_tolerance_) {
    q.normal = pseudo.isZero(0.0) ? face_normals_[q.triangle] : pseudo;
  } else if (q.feature == TriangleFeature::Face) {
    q.normal = pseudo;  // exact: in the face region diff is along the (outward) face normal
  } else {
    q.normal = sign * diff / best;
  }
  return q;
}

MeshPointQuery TriangleMesh::closest_on_mesh(const Vec3& point_local) const {
  std::vector<int> all(triangles_.size());
  for (int t = 0; t < triangle_count(); ++t) all[t] = t;
  return closest_on_mesh(point_local, all);
}

void TriangleMesh::triangles_overlapping(const Vec3& lo, const Vec3& hi,
                                         std::vector<int>& out) const {
  out.clear();
  tree_.query(Aabb{lo, hi}, out);
  std::sort(out.begin(), out.end());
}

std::vector<int> TriangleMesh::triangles_overlapping(const Vec3& lo, const Vec3& hi) const {
  std::vector<int> out;
  triangles_overlapping(lo, hi, out);
  return out;
}

}  // namespace stemsim
