// Segment-on-mesh line quadrature (axis_quadrature.hpp): the flat-region fast path, the exact
// signed distance with bisected contact edges elsewhere, and the end-contact law of free ends.
#include <algorithm>
#include <cmath>
#include <vector>

#include "contact/end_bearing.hpp"
#include "contact_stage/axis_pieces.hpp"
#include "contact_stage/axis_quadrature.hpp"
#include "contact_stage/flat_region.hpp"

namespace stemsim {

namespace {

using axis_pieces::for_each_gauss_point;
using axis_pieces::mark_outside_nodes;

}  // namespace

void mesh_quadrature(const Model& model, const SegmentAxis& A, int segment, const TriangleMesh& mesh,
                     const Eigen::Isometry3d& link_pose, std::span<const int> candidates,
                     AxisQuadrature& q, const FlatFootprint* footprint) {
  q.clear();
  if (candidates.empty()) return;
  const double R = model.segments.radius[segment];
  const int k = model.stations_per_segment;
  const Eigen::Isometry3d local_T_world = link_pose.inverse();
  const Vec3 start_local = local_T_world * A.start;
  const Vec3 dir_local = local_T_world.linear() * A.direction;

  // Only triangles within R of the axis can overlap it: if none, there is no contact. The
  // queries search these few; a query none of them reaches falls back to all candidates (its
  // overlap is negative either way, but it places the contact edge).
  const Vec3 end_local = start_local + A.length * dir_local;
  const auto& tri = mesh.triangles();
  const auto& vtx = mesh.vertices();
  // The footprint decided at the pair-list rebuild, while the axis has not moved past its
  // clearance: nothing within reach, or the plane of one flat region (flat_region.hpp).
  const bool decided = footprint != nullptr && footprint->holds(start_local, end_local);
  if (decided && footprint->kind == FlatFootprint::Kind::Clear) return;
  thread_local std::vector<int> near;
  near.clear();
  const Vec3 reach_lo = start_local.cwiseMin(end_local) - Vec3::Constant(R);
  const Vec3 reach_hi = start_local.cwiseMax(end_local) + Vec3::Constant(R);
  for (const int t : decided ? std::span<const int>() : candidates) {
    if (mesh.is_degenerate(t)) continue;
    // Conservative: the triangle's box apart from the axis's box grown by R (the candidates
    // were found with the pair-list skin added, and the plate around the footprint is many
    // triangles), or both axis ends farther than R from its plane, on one side.
    const Aabb& box = mesh.triangle_aabb(t);
    if ((box.lo.array() > reach_hi.array()).any() || (box.hi.array() < reach_lo.array()).any()) continue;
    const Vec3& n = mesh.face_normal(t);
    const Vec3& a = vtx[tri[t][0]];
    const double h0 = n.dot(start_local - a), h1 = n.dot(end_local - a);
    if ((h0 > R && h1 > R) || (h0 < -R && h1 < -R)) continue;
    near.push_back(t);
  }
  if (!decided && near.empty()) return;
  auto query = [&](double s) {
    const Vec3 p = start_local + s * dir_local;
    MeshPointQuery m = mesh.closest_on_mesh(p, near);
    if (!std::isfinite(m.signed_distance)) m = mesh.closest_on_mesh(p, candidates);
    return m;
  };
  const Mat3 rot = link_pose.linear();
  // Every field afresh (the storage is reused; an end contact scales its run's share).
  q.runs[0] = AxisRun{};
  AxisRun& run = q.runs[0];
  run.side = 0;
  run.segment = segment;
  run.first = 0;
  int current = 0;  // the run the points go to
  const HistoryGrid grid = history_grid(model, segment);
  auto add_point = [&](double s, double weight, double overlap, const Vec3& normal_local,
                       const Vec3& surface_local) {
    if (overlap <= 0.0 || q.count >= AxisQuadrature::kMaxPoints) return;
    AxisPoint& p = q.points[q.count++];
    // Every field afresh: the quadrature's storage is reused from contact to contact, and a
    // field left from an earlier one (an end point's end_stiffness, a stem cap's
    // history_share) would turn this into a point of another kind.
    p = AxisPoint{};
    p.weight = weight;
    p.overlap = overlap;
    p.normal = rot * normal_local;
    p.point_a = A.start + s * A.direction;
    p.point_b = link_pose * surface_local;
    p.hist_a = grid.at(s);
    p.hist_b = HistoryAt{};
    p.s = s;
    p.run = static_cast<std::uint8_t>(current);
    q.deepest = std::max(q.deepest, overlap);
  };

  // A free end within R of the surface (README "Contact laws"): the end-contact law on its
  // cap's overlap R - h, w(c) k_end, and the run reaching that end at weight 1 - w(c).
  const std::uint8_t free_bits = model.segments.free_ends[segment];
  auto add_end_contact = [&](int e, double height, const Vec3& normal_local, const Vec3& surface_local) {
    if (!(free_bits & (1u << e)) || !std::isfinite(height) || height >= R || q.count == 0 ||
        q.count >= AxisQuadrature::kMaxPoints)
      return;
    const Vec3 outward_local = e == 0 ? Vec3(-dir_local) : dir_local;
    const double w = end_on_weight(std::max(0.0, -outward_local.dot(normal_local)));
    if (w <= 0.0) return;
    const double s_end = e == 0 ? 0.0 : A.length;
    for (int r = 0; r < q.run_count; ++r) {
      AxisRun& run_e = q.runs[r];
      if (std::abs(e == 0 ? run_e.lo : A.length - run_e.hi) > 1e-12 * A.length) continue;
      run_e.share *= 1.0 - w;
      for (int i = run_e.first; i < run_e.last; ++i) q.points[i].weight *= 1.0 - w;
    }
    AxisPoint& p = q.points[q.count++];
    p = AxisPoint{};
    p.weight = 1.0;
    p.overlap = R - height;
    p.normal = rot * normal_local;
    p.point_a = A.start + s_end * A.direction;
    p.point_b = link_pose * surface_local;
    p.hist_b.lo = -1;
    p.s = s_end;
    p.end_stiffness = w * model.segments.end_stiffness[segment];
    p.run = AxisPoint::kNoRun;
    q.deepest = std::max(q.deepest, p.overlap);
  };

  if (const int plane = decided ? footprint->plane : flat_region(mesh, start_local, end_local, near);
      plane >= 0) {
    // The axis over one flat region (a segment lying on a flat plate, across any number of its
    // triangles): the signed distance is the plane's, linear along the axis,
    // d(s) = R - n.(p(s) - a), exact without a query.
    const Vec3& n = mesh.face_normal(plane);
    const Vec3& a = vtx[tri[plane][0]];
    const double h0 = n.dot(start_local - a), slope = n.dot(dir_local);  // m, m/m
    double lo = 0.0, hi = A.length;
    // R - h0 - s slope > 0
    if (std::abs(slope) <= 1e-300) {
      if (R - h0 <= 0.0) return;
    } else if (slope > 0.0) {
      hi = std::min(hi, (R - h0) / slope);
    } else {
      lo = std::max(lo, (R - h0) / slope);
    }
    if (hi <= lo) return;
    run.lo = lo;
    run.hi = hi;
    run.lo_edge = lo > 0.0;
    run.hi_edge = hi < A.length;
    mark_outside_nodes(model, run, [&](double s) { return R - h0 - s * slope; });
    for_each_gauss_point(
        model, segment, lo, hi,
        [&](double s, double weight) {
          const Vec3 p = start_local + s * dir_local;
          const double height = h0 + s * slope;
          add_point(s, weight, R - height, n, Vec3(p - height * n));
        },
        /*linear_overlap=*/true);
    // d is linear: its largest value is at an end of the contact (the point laws' delta).
    q.deepest = std::max(R - h0 - lo * slope, R - h0 - hi * slope);
    q.constant_normal = true;
    run.last = q.count;
    if (q.count > 0) q.run_count = 1;
    for (int e = 0; e < 2; ++e) {
      const double height = h0 + (e == 0 ? 0.0 : A.length) * slope;
      const Vec3 p = start_local + (e == 0 ? 0.0 : A.length) * dir_local;
      add_end_contact(e, height, n, Vec3(p - height * n));
    }
    return;
  }

  const MeshPointQuery first = query(0.0), last = query(A.length);
  // General surface: the exact signed distance at samples two per node spacing (the segment's
  // ends, its nodes and the midpoints between them), the contact edges by bisection on it, and
  // every quadrature point queried exactly (no interpolation: a curved part keeps its full
  // overlap between samples).
  const double spacing = A.length / k;  // m between nodes
  const int samples = 2 * k + 1;
  std::array<double, 2 * kMaxHistoryNodes + 1> position{}, overlap{};
  for (int i = 0; i < samples; ++i) position[i] = 0.5 * i * spacing;
  for (int i = 0; i < samples; ++i) {
    const MeshPointQuery m = i == 0 ? first : (i == samples - 1 ? last : query(position[i]));
    overlap[i] = R - m.signed_distance;
    q.deepest = std::max(q.deepest, overlap[i]);
  }
  auto overlap_at = [&](double s) { return R - query(s).signed_distance; };
  auto edge = [&](double s_out, double s_in) {  // overlap(s_out) <= 0 < overlap(s_in)
    for (int it = 0; it < 40 && std::abs(s_in - s_out) > 1e-9 * A.length; ++it) {
      const double mid = 0.5 * (s_in + s_out);
      (overlap_at(mid) > 0.0 ? s_in : s_out) = mid;
    }
    return s_in;
  };
  // One run per contact interval: a segment over two bumps (a roller pair, a ribbed plate)
  // gets two runs, so no history node between them is interpolated across the gap.
  bool open = false;
  auto close_run = [&] {
    AxisRun& r = q.runs[current];
    r.last = q.count;
    mark_outside_nodes(model, r, overlap_at);
    open = false;
  };
  for (int i = 0; i + 1 < samples; ++i) {
    const double d0 = overlap[i], d1 = overlap[i + 1];
    if (d0 <= 0.0 && d1 <= 0.0) continue;
    double lo = position[i], hi = position[i + 1];
    if (d0 <= 0.0) lo = edge(lo, hi);
    if (d1 <= 0.0) hi = edge(hi, lo);
    if (!open) {
      // A new run, or the last one continued when all are taken (kMaxRuns).
      if (q.run_count < AxisQuadrature::kMaxRuns) {
        current = q.run_count++;
        AxisRun& r = q.runs[current];
        r = AxisRun{};
        r.side = 0;
        r.segment = segment;
        r.first = q.count;
        r.lo = lo;
        r.lo_edge = d0 <= 0.0;
      }
      open = true;
    }
    AxisRun& r = q.runs[current];
    r.hi = hi;
    r.hi_edge = d1 <= 0.0;
    for_each_gauss_point(model, segment, lo, hi, [&](double s, double weight) {
      const MeshPointQuery m = query(s);
      add_point(s, weight, R - m.signed_distance, m.normal, m.point);
    });
    if (d1 <= 0.0) close_run();
  }
  if (open) close_run();
  // Runs without points (every quadrature point at zero overlap) are dropped from the end.
  while (q.run_count > 0 && q.runs[q.run_count - 1].last <= q.runs[q.run_count - 1].first) --q.run_count;
  if (q.count == 0) q.run_count = 0;
  add_end_contact(0, first.signed_distance, first.normal, first.point);
  add_end_contact(1, last.signed_distance, last.normal, last.point);
}


}  // namespace stemsim
