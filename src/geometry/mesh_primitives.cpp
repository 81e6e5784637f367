#include "geometry/mesh_primitives.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stemsim {

TriangleMesh make_box_mesh(const Vec3& h) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) {  // vertex i: bit 0 -> x, bit 1 -> y, bit 2 -> z
    v.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  // Each face as a quad (a, b, c, d) counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6},   // -z, +z
                           {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                           {0, 4, 6, 2}, {1, 3, 7, 5}};  // -x, +x
  std::vector<std::array<int, 3>> t;
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return TriangleMesh(std::move(v), std::move(t));
}

TriangleMesh make_plate_mesh(double size_x, double size_y, int nx, int ny) {
  if (nx < 1 || ny < 1) throw std::invalid_argument("make_plate_mesh: nx, ny must be >= 1");
  std::vector<Vec3> v;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) v.emplace_back(size_x * i / nx, size_y * j / ny, 0.0);
  }
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return TriangleMesh(std::move(v), std::move(t));
}

TriangleMesh make_cylinder_mesh(double radius, double half_length, int sides) {
  if (sides < 3) throw std::invalid_argument("make_cylinder_mesh: sides must be >= 3");
  std::vector<Vec3> v;
  for (int k = 0; k < sides; ++k) {  // 2k: bottom ring, 2k+1: top ring
    const double phi = 2.0 * std::numbers::pi * k / sides;
    v.emplace_back(radius * std::cos(phi), radius * std::sin(phi), -half_length);
    v.emplace_back(radius * std::cos(phi), radius * std::sin(phi), half_length);
  }
  const int bottom = static_cast<int>(v.size());
  v.emplace_back(0.0, 0.0, -half_length);
  const int top = bottom + 1;
  v.emplace_back(0.0, 0.0, half_length);
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < sides; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1;
    const int b1 = 2 * ((k + 1) % sides), t1 = b1 + 1;
    t.push_back({b0, b1, t1});  // side, outward
    t.push_back({b0, t1, t0});
    t.push_back({bottom, b1, b0});  // bottom cap, normal -z
    t.push_back({top, t0, t1});     // top cap, normal +z
  }
  return TriangleMesh(std::move(v), std::move(t));
}

}  // namespace stemsim
