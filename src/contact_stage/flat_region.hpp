#pragma once
// Flat regions of a machine mesh under a segment's axis (mesh_quadrature.hpp): where every
// triangle within reach lies in one plane and the axis stays over their union, the signed
// distance to the mesh is the plane's, linear along the axis, exact without a closest-point
// query. Decided per step (flat_region) or once per pair-list rebuild with the clearance the
// axis has before it could leave the region (FlatFootprint).
#include <span>
#include <vector>

#include "core/vec.hpp"
#include "geometry/triangle_mesh.hpp"

namespace stemsim {

/// The plane's triangle when the axis p0-p1 (mesh coordinates) lies over one flat region of
/// the mesh: every triangle of `near` lies in one plane (normals and offsets equal to
/// rounding), the projection of p0 lies in one of them (closed), and the projected axis crosses
/// no border of their union (an edge whose other face is not one of them). Then the projection
/// of the whole axis lies in the union and no near triangle is closer than the plane. -1
/// otherwise.
int flat_region(const TriangleMesh& mesh, const Vec3& p0, const Vec3& p1, const std::vector<int>& near);

/// What a segment's candidate triangles of one link are, decided at the pair-list rebuild
/// and valid while both axis ends stay within `clearance` of where they were then (mesh
/// coordinates; `holds`):
/// - Clear: no candidate is within R of the axis (each lies beyond R + clearance from both
///   ends, on one side of its plane): no contact.
/// - Plane: every candidate within reach lies in the plane of triangle `plane`, the projected
///   axis lies in their union, and `clearance` is at most its distance (in the plane) to any
///   border of that union: the projected axis cannot leave the union before an end has moved
///   that far, so the signed distance is the plane's.
/// - General: neither (edges, curved parts, several planes within reach): per-step queries.
/// `clearance` is capped by the reach the candidates were found with (R + skin), so no
/// triangle left out by the height test comes within R either.
struct FlatFootprint {
  enum class Kind : unsigned char { General, Clear, Plane };
  Kind kind = Kind::General;
  int plane = -1;                 // triangle of the plane (Kind::Plane)
  double clearance = 0.0;         // m, how far an axis end may move (mesh coordinates)
  Vec3 end0 = Vec3::Zero(), end1 = Vec3::Zero();  // m, the axis ends at the decision
  bool holds(const Vec3& p0, const Vec3& p1) const {
    const double c2 = clearance * clearance;
    return kind != Kind::General && (p0 - end0).squaredNorm() < c2 && (p1 - end1).squaredNorm() < c2;
  }
};

/// The footprint of the axis p0-p1 (mesh coordinates) of radius R over `candidates` (the
/// triangles found within R + skin of it), for axis ends that may move up to `skin`.
FlatFootprint flat_footprint(const TriangleMesh& mesh, const Vec3& p0, const Vec3& p1, double R,
                             double skin, std::span<const int> candidates);

}  // namespace stemsim
