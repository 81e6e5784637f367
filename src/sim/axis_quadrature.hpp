#pragma once
// Line integration of a contact along a segment axis (physics.md §2 "Contact geometry"):
// the deformation d(s) varies along the axis; the contact force is the integral of f(d(s))
// over the part of the axis in contact. Quadrature points are laid per history station, so
// each point reads and writes one station's history.
#include <array>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "core/vec.hpp"
#include "geometry/triangle_mesh.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"

namespace stemsim {

struct AxisPoint {
  double weight = 0.0;   // m of axis length this point stands for
  double overlap = 0.0;  // m, radial overlap (stem pair: R_a + R_b - distance between axes)
  Vec3 normal = Vec3::Zero();   // unit, world: pushes segment a away from its partner
  Vec3 point_a = Vec3::Zero();  // m, world: the point on a's axis
  Vec3 point_b = Vec3::Zero();  // m, world: foot on b's axis, or closest point on the mesh
  int station_a = -1;           // history station of a
  int station_b = -1;           // history station of b (stem pairs), -1 for a mesh
};

struct AxisQuadrature {
  static constexpr int kMaxPoints = 64;
  std::array<AxisPoint, kMaxPoints> points;
  int count = 0;
  /// m, the largest overlap along the axis (exact, not just at the quadrature nodes): the
  /// delta of the point laws (seed Eq. 1, 2). 0 when there is no contact.
  double deepest = 0.0;
};

/// A segment's axis at the current state, computed once per step for all its contacts.
struct SegmentAxis {
  Vec3 start = Vec3::Zero();      // m, world: the end at s = 0
  Vec3 direction = Vec3::UnitX(); // unit, world
  double length = 0.0;            // m
};
void compute_segment_axes(const Model& model, const State& state, std::vector<SegmentAxis>& axes);

/// Stem pair: integrates along a's axis over the points whose foot on b's axis lies within b
/// (so the segments of a stem chain share a crossing without double counting) and whose axis
/// distance is below R_a + R_b. Per station, 3-point Gauss–Legendre on the contact interval,
/// which is found exactly from the quadratic distance to b's axis line.
void stem_pair_quadrature(const Model& model, const std::vector<SegmentAxis>& axes, int a, int b,
                          AxisQuadrature& q);

/// Segment on a machine mesh at world pose `link_pose`: the signed distance to the mesh (one
/// closest feature, so no double counting across triangles) is sampled at the station ends
/// and midpoints, interpolated linearly in between (exact on flat faces), and f is integrated
/// on the overlapping part with 2-point Gauss–Legendre per half-station.
void mesh_quadrature(const Model& model, const SegmentAxis& axis, int segment, const TriangleMesh& mesh,
                     const Eigen::Isometry3d& link_pose, std::span<const int> candidates,
                     AxisQuadrature& q);

}  // namespace stemsim
