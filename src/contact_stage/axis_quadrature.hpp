#pragma once
// Line integration of a contact along segment axes (stem_pair_quadrature.cpp, mesh_quadrature.cpp;
// their shared pieces in axis_pieces.hpp) (physics.md §2 "Contact geometry"): the
// deformation d(s) varies along the axis; the contact force is the integral of f(d(s)) over
// the part of the axis in contact.
//
// Stem pairs are integrated along both axes, each with half weight (a run along a's axis with
// the feet on b, a run along b's axis with the feet on a), so the result does not depend on
// which stem has the lower id and each stem's history is written from the profile along its
// own axis. Feet past the partner segment's inner joint are left out (the chain's next segment
// takes them); feet past a free stem end meet its capsule end cap ("cap points").
//
// Stem ends (README "Contact laws", contact/end_bearing.hpp). Let an end E of stem y lie within
// reach of x, N the unit direction from x's axis to E and c = -u_out . N (1: y's end points
// straight into x's side). Then
// - x's cap points (those facing E) are loaded by y's end in series with x's transverse law:
//   a blend of the stem-pair series law, share 1 - c^2, and x alone taking the overlap (the end,
//   axially far stiffer, as good as rigid), share c^2; weight (sin^2 theta + c^2) / 2, theta the
//   angle between the axes (x's view is the only one there, y's axis does not go on past E;
//   a cap lying across x counts like any crossing, at half weight, and an end lying along x not
//   at all: a stem's cut end does not reach past its length);
// - y's own run (along its axis near E) has its weight and the deformation it writes scaled by
//   1 - c^2 rho, rho = (overlap at E) / (deepest overlap of that run): an end pushed into a side
//   is carried by the side's chord, not by a sliver of its own transverse law; c = 0 (a stem end
//   lying across another) leaves both views at half weight, as for any crossing;
// - end to end: the end-contact law, w(c_x) w(c_y) times the two ends' k_end in series, on the
//   overlap of the two caps.
// A segment on a mesh with a free end within R of the surface: the end-contact law on the cap's
// overlap, w(c) k_end, and the transverse law's points of that run at weight 1 - w(c).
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
  // Stem pairs: the share of the point where the partner is a stem end bearing axially (c^2
  // above): the run's own stem takes the whole overlap there.
  double rigid_partner = 0.0;
  // Cap points: the stem end they face (index into AxisQuadrature::cap_ends, kNoEnd: none)
  // and the weight without the factor sin^2 theta + c^2 (m), for the blend's own forces.
  std::uint8_t cap_end = kNoEnd;
  double cap_base_weight = 0.0;
  // Factor on the deformation the point writes into its stem's history (cap points:
  // min(1, sin^2 theta + c^2), so a cap that carries nothing crushes nothing; else 1).
  double history_share = 1.0;
  // > 0: an end-contact point (N/m, w k_end): force end_stiffness * overlap (N, not per
  // length), at no run (run = kNoRun), writing no history.
  double end_stiffness = 0.0;
  std::uint8_t run = 0;         // index into AxisQuadrature::runs
  static constexpr std::uint8_t kNoRun = 255;
  static constexpr std::uint8_t kNoEnd = 255;
};

/// The rate of a geometric quantity of a stem pair under the rigid motions of its two segments:
/// dq/dt = v_own . v + w_own . w + v_other . v' + w_other . w' (v, w: the first segment's
/// centre velocity and angular velocity, v', w': the other's). A force that makes U(q) a
/// potential is -dU/dq times these (the force on the first segment -dU/dq v_own, ...).
struct GeometryRate {
  Vec3 v_own = Vec3::Zero(), w_own = Vec3::Zero();
  Vec3 v_other = Vec3::Zero(), w_other = Vec3::Zero();
};

/// A free stem end E of one segment of a pair (the "owner") within reach of the other's axis:
/// the rates of its c = -u_out . N and of its cap's overlap, owner first. The cap blend's weight
/// (sin^2 theta + c^2), its rigid share c^2 and a run's share 1 - c^2 rho make the stored energy
/// depend on c, theta and rho, so the contact carries -dU/dc grad c (and the like) besides the
/// points' normal forces: without them the blend would do no work while its energy changes (a
/// crossing near an end gained 0.05 J that way in a 40-straw bed).
struct CapEndRate {
  bool present = false;
  std::uint8_t owner_side = 0;  // 0: the end is segment a's, 1: b's
  double c = 0.0;
  GeometryRate cos_rate;   // dc/dt
  GeometryRate deep_rate;  // d(overlap of the cap with the partner capsule)/dt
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
  // Factor on the deformation the run writes into its stem's history (1 - c^2 rho or 1 - w at
  // a stem end bearing axially, else 1; the points' weights carry it too).
  double share = 1.0;
  // Stem pairs with share = 1 - c^2 rho < 1: the own end that sets it (index into
  // AxisQuadrature::cap_ends), rho = cap overlap / deepest overlap of the run (clamped at 1:
  // rho_capped), the deepest overlap (m) and its rate (own segment first), for the forces of
  // the share's geometry.
  int share_end = -1;
  double share_rho = 0.0;
  bool rho_capped = false;
  double share_deepest = 0.0;
  GeometryRate deepest_rate;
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
  /// Every point's normal is one plane's (a segment over a flat region of a mesh): the normals
  /// do not turn as the segment moves, so the contact has no geometric stiffness.
  bool constant_normal = false;
  /// Stem pairs: the free ends within reach (0, 1: a's at s = 0, l; 2, 3: b's) and the axes'
  /// u_a . u_b and u_a x u_b, for the forces of the cap blend (CapEndRate).
  std::array<CapEndRate, 4> cap_ends;
  double axis_cos = 0.0;
  Vec3 axis_cross = Vec3::Zero();
  bool any_cap_point = false;
  bool any_share = false;  // a run has share < 1 (AxisRun::share_end)
  void clear() {
    count = 0;
    run_count = 0;
    deepest = 0.0;
    constant_normal = false;
    any_cap_point = false;
    any_share = false;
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
/// lying over the inside of one flat region takes the plane (exact, no query): decided by
/// `footprint` (flat_region.hpp; from the pair-list rebuild) while it holds, else per call.
struct FlatFootprint;
void mesh_quadrature(const Model& model, const SegmentAxis& axis, int segment, const TriangleMesh& mesh,
                     const Eigen::Isometry3d& link_pose, std::span<const int> candidates,
                     AxisQuadrature& q, const FlatFootprint* footprint = nullptr);

}  // namespace stemsim
