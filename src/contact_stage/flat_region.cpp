#include "contact_stage/flat_region.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace stemsim {

namespace {

constexpr double kParallel = 1e-12;  // 1 - cos of the angle between normals
constexpr double kOffset = 1e-12;    // m, between planes

/// 2-D cross product (z of a x b) of plane coordinates.
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// True when the closed segments p0-p1 and q0-q1 (plane coordinates) touch or cross.
bool segments_touch(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                    const Eigen::Vector2d& q1) {
  const Eigen::Vector2d r = p1 - p0, t = q1 - q0;
  const double o1 = cross2(r, q0 - p0), o2 = cross2(r, q1 - p0);
  const double o3 = cross2(t, p0 - q0), o4 = cross2(t, p1 - q0);
  if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) &&
      ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0)))
    return true;
  // Collinear or touching at an end: the bounding boxes decide (conservative: touching counts).
  auto within = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return c.x() >= std::min(a.x(), b.x()) && c.x() <= std::max(a.x(), b.x()) &&
           c.y() >= std::min(a.y(), b.y()) && c.y() <= std::max(a.y(), b.y());
  };
  return (o1 == 0.0 && within(p0, p1, q0)) || (o2 == 0.0 && within(p0, p1, q1)) ||
         (o3 == 0.0 && within(q0, q1, p0)) || (o4 == 0.0 && within(q0, q1, p1));
}

/// Distance from point x to the segment a-b (plane coordinates).
double point_segment_distance(const Eigen::Vector2d& x, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (x - (a + t * ab)).norm();
}

/// Distance between the closed segments p0-p1 and q0-q1 (0 where they touch): otherwise the
/// smallest of the four end-to-segment distances.
double segment_distance(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                        const Eigen::Vector2d& q1) {
  if (segments_touch(p0, p1, q0, q1)) return 0.0;
  return std::min({point_segment_distance(p0, q0, q1), point_segment_distance(p1, q0, q1),
                   point_segment_distance(q0, p0, p1), point_segment_distance(q1, p0, p1)});
}

/// Coordinates in the plane through `origin` with unit normal n.
struct PlaneFrame {
  Vec3 origin, u, v;
  PlaneFrame(const Vec3& o, const Vec3& n) : origin(o), u(n.unitOrthogonal()), v(n.cross(u)) {}
  Eigen::Vector2d operator()(const Vec3& x) const { return {u.dot(x - origin), v.dot(x - origin)}; }
};

/// True when every triangle of `faces` lies in the plane of faces.front().
bool coplanar(const TriangleMesh& mesh, std::span<const int> faces) {
  const int base = faces.front();
  const Vec3& n = mesh.face_normal(base);
  const auto& vtx = mesh.vertices();
  const auto& tri = mesh.triangles();
  const Vec3& origin = vtx[tri[base][0]];
  for (const int t : faces) {
    if (t == base) continue;
    if (mesh.face_normal(t).dot(n) < 1.0 - kParallel) return false;
    if (std::abs(n.dot(vtx[tri[t][0]] - origin)) > kOffset) return false;
  }
  return true;
}

/// True when the projection of x lies in one of `faces` (closed; counter-clockwise seen along
/// the plane's normal).
bool projects_into(const TriangleMesh& mesh, const PlaneFrame& flat, const Vec3& x, std::span<const int> faces) {
  const auto& vtx = mesh.vertices();
  const auto& tri = mesh.triangles();
  const Eigen::Vector2d a = flat(x);
  for (const int t : faces) {
    const Eigen::Vector2d t0 = flat(vtx[tri[t][0]]), t1 = flat(vtx[tri[t][1]]), t2 = flat(vtx[tri[t][2]]);
    if (cross2(t1 - t0, a - t0) >= 0.0 && cross2(t2 - t1, a - t1) >= 0.0 && cross2(t0 - t2, a - t2) >= 0.0)
      return true;
  }
  return false;
}

/// Calls visit(edge) for every border edge of the union of `faces` (an edge whose other face
/// is not one of them); `faces_sorted` holds them in ascending order.
template <class Visit>
bool for_each_border(const TriangleMesh& mesh, std::span<const int> faces, const std::vector<int>& faces_sorted,
                     Visit&& visit) {
  auto is_member = [&](int face) { return std::binary_search(faces_sorted.begin(), faces_sorted.end(), face); };
  for (const int t : faces) {
    for (int k = 0; k < 3; ++k) {
      const MeshEdge& e = mesh.edge(mesh.edge_of(t, k));
      const int other = e.faces[0] == t ? e.faces[1] : e.faces[0];
      if (e.face_count == 2 && other >= 0 && is_member(other)) continue;  // inside the union
      if (!visit(e)) return false;
    }
  }
  return true;
}

}  // namespace

int flat_region(const TriangleMesh& mesh, const Vec3& p0, const Vec3& p1, const std::vector<int>& near) {
  if (!coplanar(mesh, near)) return -1;
  const int base = near.front();
  const auto& vtx = mesh.vertices();
  const PlaneFrame flat(vtx[mesh.triangles()[base][0]], mesh.face_normal(base));
  if (!projects_into(mesh, flat, p0, near)) return -1;
  thread_local std::vector<int> sorted;
  sorted.assign(near.begin(), near.end());
  std::sort(sorted.begin(), sorted.end());
  const Eigen::Vector2d a = flat(p0), b = flat(p1);
  const bool inside = for_each_border(mesh, near, sorted, [&](const MeshEdge& e) {
    return !segments_touch(a, b, flat(vtx[e.vertices[0]]), flat(vtx[e.vertices[1]]));
  });
  return inside ? base : -1;
}

FlatFootprint flat_footprint(const TriangleMesh& mesh, const Vec3& p0, const Vec3& p1, double R,
                             double skin, std::span<const int> candidates) {
  FlatFootprint fp;
  fp.end0 = p0;
  fp.end1 = p1;
  // The triangles the axis can reach while its ends move less than `skin`: not degenerate,
  // and not with both ends beyond R + skin on one side of its plane.
  const double reach = R + skin;
  thread_local std::vector<int> within;
  within.clear();
  const auto& vtx = mesh.vertices();
  const auto& tri = mesh.triangles();
  for (const int t : candidates) {
    if (mesh.is_degenerate(t)) continue;
    const Vec3& n = mesh.face_normal(t);
    const Vec3& a = vtx[tri[t][0]];
    const double h0 = n.dot(p0 - a), h1 = n.dot(p1 - a);
    if ((h0 > reach && h1 > reach) || (h0 < -reach && h1 < -reach)) continue;
    within.push_back(t);
  }
  if (within.empty()) {
    fp.kind = FlatFootprint::Kind::Clear;
    fp.clearance = skin;
    return fp;
  }
  if (!coplanar(mesh, within)) return fp;
  const int base = within.front();
  const PlaneFrame flat(vtx[tri[base][0]], mesh.face_normal(base));
  if (!projects_into(mesh, flat, p0, within)) return fp;
  thread_local std::vector<int> sorted;
  sorted.assign(within.begin(), within.end());
  std::sort(sorted.begin(), sorted.end());
  const Eigen::Vector2d a = flat(p0), b = flat(p1);
  double clearance = skin;
  for_each_border(mesh, within, sorted, [&](const MeshEdge& e) {
    clearance = std::min(clearance, segment_distance(a, b, flat(vtx[e.vertices[0]]), flat(vtx[e.vertices[1]])));
    return clearance > 0.0;
  });
  if (!(clearance > 0.0)) return fp;  // the axis touches a border of the region
  fp.kind = FlatFootprint::Kind::Plane;
  fp.plane = base;
  fp.clearance = clearance;
  return fp;
}

}  // namespace stemsim
