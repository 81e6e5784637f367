#pragma once
// Which feature of a triangle (a, b, c) = (vertex 0, 1, 2) a closest point lies on.
// Edge k joins vertex k and vertex (k+1)%3: Edge0 = ab, Edge1 = bc, Edge2 = ca.

namespace stemsim {

enum class TriangleFeature { Face, Edge0, Edge1, Edge2, Vertex0, Vertex1, Vertex2 };

inline bool is_edge(TriangleFeature f) {
  return f == TriangleFeature::Edge0 || f == TriangleFeature::Edge1 || f == TriangleFeature::Edge2;
}
inline bool is_vertex(TriangleFeature f) {
  return f == TriangleFeature::Vertex0 || f == TriangleFeature::Vertex1 ||
         f == TriangleFeature::Vertex2;
}
/// 0..2 for an edge or a vertex feature, -1 for Face.
inline int feature_index(TriangleFeature f) {
  switch (f) {
    case TriangleFeature::Edge0:
    case TriangleFeature::Vertex0:
      return 0;
    case TriangleFeature::Edge1:
    case TriangleFeature::Vertex1:
      return 1;
    case TriangleFeature::Edge2:
    case TriangleFeature::Vertex2:
      return 2;
    case TriangleFeature::Face:
      break;
  }
  return -1;
}
inline TriangleFeature edge_feature(int k) {
  constexpr TriangleFeature kEdges[3] = {TriangleFeature::Edge0, TriangleFeature::Edge1,
                                         TriangleFeature::Edge2};
  return kEdges[k];
}
inline TriangleFeature vertex_feature(int k) {
  constexpr TriangleFeature kVertices[3] = {TriangleFeature::Vertex0, TriangleFeature::Vertex1,
                                            TriangleFeature::Vertex2};
  return kVertices[k];
}
/// Feature of the point at parameter t in [0,1] along edge k (vertex k at t = 0).
inline TriangleFeature edge_parameter_feature(int k, double t) {
  if (t <= 0.0) return vertex_feature(k);
  if (t >= 1.0) return vertex_feature((k + 1) % 3);
  return edge_feature(k);
}

}  // namespace stemsim
