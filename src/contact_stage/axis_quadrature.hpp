#pragma once
// Line integration of a contact along segment axes (physics.md §2 "Contact geometry"): the
// deformation d(s) varies along the axis; the contact force is the integral of f(d(s)) over
// the part of the axis in contact.
//
// Stem pairs are integrated along both axes, each with half weight (a run along a's axis with
// the feet on b, a run along b's axis with the feet on a), so the result does not depend on
// which stem has the lower id and each stem's history is written from the profile along its
// own axis. Feet past the partner segment's ends are left out (the chain's next segment takes
// them); the capsule end caps take no part yet (README "Contact laws").
//
// Every quadrature point reads the plastic history of its own location: d_max interpolated
// linearly between the history nodes of the stem (HistoryAt).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "core/vec.hpp"
#include "geometry/triangle_mesh.hpp"
#include "model/model.hpp"
#include "model/state.hpp"
#include "stems/history_nodes.hpp"

namespace stemsim {

struct AxisPoint {
  double weight = 0.0;   // m of axis length this point stands for (times the run's share)
  double overlap = 0.0;  // m, radial overlap (stem pair: R_a + R_b - distance between axes)
  Vec3 normal = Vec3::Zero();   // unit, world: pushes segment a away from its partner
  Vec3 point_a = Vec3::Zero();  // m, world: the point on (or of) a's axis
  Vec3 point_b = Vec3::Zero();  // m, world: on b's axis, or the closest point on the mesh
  HistoryAt hist_a;             // a's history at point_a
  HistoryAt hist_b;             // b's history at point_b (stem pairs; lo = -1 for a mesh)
  double s = 0.0;               // m along the run's own axis (history writes)
  std::uint8_t run = 0;         // index into AxisQuadrature::runs
};

/// The points of one integration direction, in increasing s along the run's own axis.
struct AxisRun {
  std::uint8_t side = 0;  // 0: along a's axis (own stem a), 1: along b's axis (own stem b)
  int segment = -1;       // the segment whose axis the run follows
  double lo = 0.0, hi = 0.0;          // m, the run's extent on that axis
  bool lo_edge = false, hi_edge = false;  // the overlap vanishes there (contact edge)
  // The history node just past each end (station index, -1 none) and the signed overlap there
  // (m; < 0 past a contact edge): the profile's continuation, written so that every point lies
  // between written nodes and the interpolation stays below a concave profile.
  int lo_out_node = -1, hi_out_node = -1;
  double lo_out_overlap = 0.0, hi_out_overlap = 0.0;
  int first = 0, last = 0;            // points [first, last)
};

struct AxisQuadrature {
  static constexpr int kMaxPoints = 256;
  static constexpr int kMaxRuns = 6;
  std::array<AxisPoint, kMaxPoints> points;
  int count = 0;
  std::array<AxisRun, kMaxRuns> runs;
  int run_count = 0;
  /// m, the largest overlap along the axes (exact, not just at the quadrature nodes): the
  /// delta of the point laws (seed Eq. 1, 2). 0 when there is no contact.
  double deepest = 0.0;
  void clear() {
    count = 0;
    run_count = 0;
    deepest = 0.0;
  }
};

/// A segment's axis at the current state, computed once per step for all its contacts.
struct SegmentAxis {
  Vec3 start = Vec3::Zero();      // m, world: the end at s = 0
  Vec3 direction = Vec3::UnitX(); // unit, world
  double length = 0.0;            // m
};
void compute_segment_axes(const Model& model, const State& state, std::vector<SegmentAxis>& axes);

/// Stem pair a, b: a run along a's axis and one along b's axis (see the top of this file).
/// Each run covers its axis points within R_a + R_b of the partner's axis whose foot lies on the
/// partner segment, split into pieces at the history nodes, 2-point Gauss–Legendre per piece;
/// the contact interval is exact (quadratic distance to the partner's line).
void stem_pair_quadrature(const Model& model, const std::vector<SegmentAxis>& axes, int a, int b,
                          AxisQuadrature& q);

/// Segment on a machine mesh at world pose `link_pose`: the signed distance to the mesh (one
/// closest feature, so no double counting across triangles) at every quadrature point, the
/// contact edges found by bisection on the exact distance, pieces split at the history nodes
/// and refined where the closest feature changes, 2-point Gauss–Legendre per piece. A segment
/// lying over the inside of one flat face takes the plane (exact, two queries).
void mesh_quadrature(const Model& model, const SegmentAxis& axis, int segment, const TriangleMesh& mesh,
                     const Eigen::Isometry3d& link_pose, std::span<const int> candidates,
                     AxisQuadrature& q);

}  // namespace stemsim
