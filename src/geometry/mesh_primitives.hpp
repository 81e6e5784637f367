#pragma once
// Simple closed and open meshes (local frame, outward right-hand winding) for tests, benchmarks
// and scene builders.
#include "core/vec.hpp"
#include "geometry/triangle_mesh.hpp"

namespace stemsim {

/// Box centred at the origin, 8 vertices, 12 triangles, outward normals.
TriangleMesh make_box_mesh(const Vec3& half_extents /* m */);

/// Open rectangular plate [0, size_x] x [0, size_y] in the plane z = 0, normal +z, as an
/// nx x ny grid of squares, each split into 2 triangles along its (0,0)-(1,1) diagonal.
TriangleMesh make_plate_mesh(double size_x /* m */, double size_y /* m */, int nx, int ny);

/// Closed cylinder around the z axis, z in [-half_length, half_length], its side a prism of
/// `sides` rectangles (vertices on the circle of `radius`), caps as triangle fans around a
/// centre vertex. Outward normals.
TriangleMesh make_cylinder_mesh(double radius /* m */, double half_length /* m */, int sides);

}  // namespace stemsim
