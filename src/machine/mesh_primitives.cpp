// Tessellated URDF primitives: box, cylinder (along z), sphere. All closed, outward-wound.
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "machine/welded_mesh.hpp"

namespace stemsim {

WeldedMesh make_box(const Vec3& size) {
  const Vec3 h = 0.5 * size;
  WeldedMesh mesh;
  // Vertex i has coordinate signs from its bits: bit 0 -> x, bit 1 -> y, bit 2 -> z.
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  // Each face as a quad, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6},   // -z, +z
                           {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                           {0, 4, 6, 2}, {1, 3, 7, 5}};  // -x, +x
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

WeldedMesh make_cylinder(double radius, double length, int sides) {
  if (sides < 3) throw std::invalid_argument("make_cylinder: sides must be >= 3");
  WeldedMesh mesh;
  const double hz = 0.5 * length;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / sides;
    mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -hz);  // 2k
    mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), hz);   // 2k + 1
  }
  const int bottom_centre = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, -hz);
  const int top_centre = bottom_centre + 1;
  mesh.vertices.emplace_back(0.0, 0.0, hz);
  for (int k = 0; k < sides; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1;
    const int b1 = 2 * ((k + 1) % sides), t1 = b1 + 1;
    mesh.triangles.push_back({b0, b1, t1});  // side, outward
    mesh.triangles.push_back({b0, t1, t0});
    mesh.triangles.push_back({top_centre, t0, t1});     // +z cap
    mesh.triangles.push_back({bottom_centre, b1, b0});  // -z cap
  }
  return mesh;
}

WeldedMesh make_sphere(double radius, int subdivisions) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;  // golden ratio: icosahedron vertices
  WeldedMesh mesh;
  mesh.vertices = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                   {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& v : mesh.vertices) v.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint_of;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint_of.find(key);
      if (it != midpoint_of.end()) return it->second;
      const int index = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      midpoint_of.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& t : mesh.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  for (Vec3& v : mesh.vertices) v *= radius;
  return mesh;
}

}  // namespace stemsim
