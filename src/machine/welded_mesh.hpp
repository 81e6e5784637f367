#pragma once
// A closed triangle mesh whose coincident vertices are one vertex (shared by all triangles
// that touch it), so edges and vertices carry adjacency. Machine collision surfaces use it.
#include <array>
#include <filesystem>
#include <vector>

#include "core/vec.hpp"

namespace stemsim {

struct WeldedMesh {
  std::vector<Vec3> vertices;                 // m, in the mesh's own frame
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise
                                              // seen from outside (outward normal)
};

/// Reads every mesh of a file through assimp (STL, OBJ, PLY, ...; reader chosen by the
/// extension), applies node transforms, multiplies coordinates by `scale` (per axis, e.g. the
/// URDF `scale`) and merges all into one welded mesh. Normals are dropped before assimp joins
/// identical vertices (else an STL cube has 24 vertices); the result is then welded again in
/// double precision (tolerance 1e-9 of the bounding-box diagonal) and degenerate triangles are
/// removed. A cube STL gives 8 vertices and 12 triangles.
/// Throws InputError(file, 0, "", "a readable mesh file", <assimp's message>) when the file is
/// missing or unreadable, and InputError(..., "a mesh with triangles", ...) when it is empty.
WeldedMesh load_mesh(const std::filesystem::path& file, const Vec3& scale = Vec3::Ones());

/// Merges vertices closer than `tolerance` (m; 0 = exactly equal positions), renumbers the
/// triangles and drops triangles that lost a corner by the merge.
void weld_vertices(WeldedMesh& mesh, double tolerance);

// ---------------------------------------------------------------- primitives (URDF conventions)
/// Box of edge lengths `size` (m), centred on the origin, axes along x, y, z. 8 vertices.
WeldedMesh make_box(const Vec3& size);
/// Cylinder of `radius` and `length` (m) along local z, centred on the origin, `sides` >= 3
/// facets. Rim vertex k lies at angle 2 pi k / sides from +x, so with sides divisible by 4 the
/// mesh reaches exactly +-radius along x and y.
WeldedMesh make_cylinder(double radius, double length, int sides);
/// Sphere of `radius` (m) centred on the origin: an icosahedron subdivided `subdivisions`
/// times (20 * 4^subdivisions triangles), vertices exactly on the sphere.
WeldedMesh make_sphere(double radius, int subdivisions);

// ---------------------------------------------------------------- helpers
/// The mesh with every vertex mapped by `T` (a rigid transform keeps the winding outward).
WeldedMesh transformed(const WeldedMesh& mesh, const Eigen::Isometry3d& T);
/// Appends `part` to `into` (vertices are not welded across the two).
void append_mesh(WeldedMesh& into, const WeldedMesh& part);
/// Enclosed volume by the divergence theorem (m^3): positive for a closed outward-wound mesh.
double signed_volume(const WeldedMesh& mesh);
/// Axis-aligned bounds of the vertices (lo, hi), m. Both zero for an empty mesh.
std::array<Vec3, 2> bounds(const WeldedMesh& mesh);

}  // namespace stemsim
