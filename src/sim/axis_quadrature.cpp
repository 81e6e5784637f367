#include "sim/axis_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/parallel.hpp"

namespace stemsim {

namespace {

// Gauss–Legendre on [-1, 1].
constexpr std::array<double, 3> kGauss3Node = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr std::array<double, 3> kGauss3Weight = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
constexpr std::array<double, 2> kGauss2Node = {-0.5773502691896258, 0.5773502691896258};

int station_at(const Model& model, int segment, double s_over_length) {
  const int k = model.stations_per_segment;
  const int local = std::clamp(static_cast<int>(s_over_length * k), 0, k - 1);
  return segment * k + local;
}

/// Intersection of [lo, hi] with {s : A s^2 + 2 B s + C < 0}; false if empty.
bool clip_quadratic(double A, double B, double C, double& lo, double& hi) {
  constexpr double kFlat = 1e-18;
  if (A <= kFlat) {
    // Parallel axes: the distance is constant (B ~ 0) or linear.
    if (std::abs(B) <= kFlat) return C < 0.0;
    const double root = -C / (2.0 * B);
    if (B > 0.0) hi = std::min(hi, root); else lo = std::max(lo, root);
    return lo < hi;
  }
  const double disc = B * B - A * C;
  if (disc <= 0.0) return false;
  const double sq = std::sqrt(disc);
  lo = std::max(lo, (-B - sq) / A);
  hi = std::min(hi, (-B + sq) / A);
  return lo < hi;
}

/// True when both axis-end queries found the inside of the same triangle and every near
/// triangle lies in that triangle's plane (normals and offsets equal to rounding).
bool on_one_face(const TriangleMesh& mesh, const MeshPointQuery& first, const MeshPointQuery& last,
                 const std::vector<int>& near) {
  if (first.triangle < 0 || first.triangle != last.triangle ||
      first.feature != TriangleFeature::Face || last.feature != TriangleFeature::Face)
    return false;
  constexpr double kParallel = 1e-12;  // 1 - cos of the angle between normals
  constexpr double kOffset = 1e-12;    // m, between planes
  const Vec3& n = mesh.face_normal(first.triangle);
  const Vec3& a = mesh.vertices()[mesh.triangles()[first.triangle][0]];
  for (const int t : near) {
    if (t == first.triangle) continue;
    if (mesh.face_normal(t).dot(n) < 1.0 - kParallel) return false;
    if (std::abs(n.dot(mesh.vertices()[mesh.triangles()[t][0]] - a)) > kOffset) return false;
  }
  return true;
}

}  // namespace

void compute_segment_axes(const Model& model, const State& state, std::vector<SegmentAxis>& axes) {
  const auto n = static_cast<long>(model.segments.size());
  axes.resize(n);
#pragma omp parallel for schedule(static) if(n >= kParallelMinItems)
  for (long s = 0; s < n; ++s) {
    const Vec3 dir = state.orientation[s] * Vec3::UnitX();
    const double h = model.segments.half_length[s];
    axes[s] = {state.position[s] - h * dir, dir, 2.0 * h};
  }
}

void stem_pair_quadrature(const Model& model, const std::vector<SegmentAxis>& axes, int a, int b,
                          AxisQuadrature& q) {
  q.count = 0;
  q.deepest = 0.0;
  const SegmentAxis& A = axes[a];
  const SegmentAxis& B = axes[b];
  const double reach = model.segments.radius[a] + model.segments.radius[b];  // m
  const Vec3 r0 = A.start - B.start;
  {
    // Bounding spheres: two axis points within reach of each other put the centres within
    // both half lengths plus the reach, so beyond that there is no contact (most candidate
    // pairs leave here, before the divisions below).
    const Vec3 centre_gap = r0 + 0.5 * (A.length * A.direction - B.length * B.direction);
    const double bound = 0.5 * (A.length + B.length) + reach;
    if (centre_gap.squaredNorm() >= bound * bound) return;
  }
  const double wu = A.direction.dot(B.direction);
  const double t0 = r0.dot(B.direction);
  // Foot on b's axis: t(s) = t0 + s wu must lie in [0, l_b].
  double lo = 0.0, hi = A.length;
  if (std::abs(wu) > 1e-15) {
    double s1 = -t0 / wu, s2 = (B.length - t0) / wu;
    if (s1 > s2) std::swap(s1, s2);
    lo = std::max(lo, s1);
    hi = std::min(hi, s2);
  } else if (t0 < 0.0 || t0 > B.length) {
    return;
  }
  // A sliver (parallel segments whose feet only meet at a shared end, up to rounding) is no
  // contact: its points would have ~0 weight but still write the full overlap into the history.
  if (hi - lo <= 1e-9 * A.length) return;
  // Distance to b's line: |r_perp + s w_perp|^2 < reach^2.
  const Vec3 r_perp = r0 - t0 * B.direction;
  const Vec3 w_perp = A.direction - wu * B.direction;
  if (!clip_quadratic(w_perp.squaredNorm(), r_perp.dot(w_perp), r_perp.squaredNorm() - reach * reach,
                      lo, hi)) {
    return;
  }
  // Closest approach of the axes on [lo, hi]: the deepest overlap, for the point laws.
  {
    const double A2 = w_perp.squaredNorm(), B2 = r_perp.dot(w_perp);
    const double s_min = A2 > 1e-18 ? std::clamp(-B2 / A2, lo, hi) : (B2 > 0.0 ? lo : hi);
    q.deepest = std::max(0.0, reach - (r_perp + s_min * w_perp).norm());
  }
  const int k = model.stations_per_segment;
  const double station_length = A.length / k;
  // Only the stations the contact interval [lo, hi] reaches.
  const int st_first = std::clamp(static_cast<int>(lo / station_length), 0, k - 1);
  const int st_last = std::clamp(static_cast<int>(hi / station_length), 0, k - 1);
  for (int st = st_first; st <= st_last; ++st) {
    const double s_lo = std::max(lo, st * station_length);
    const double s_hi = std::min(hi, (st + 1) * station_length);
    if (s_hi <= s_lo) continue;
    const double mid = 0.5 * (s_lo + s_hi), half = 0.5 * (s_hi - s_lo);
    for (int g = 0; g < 3; ++g) {
      const double s = mid + half * kGauss3Node[g];
      const Vec3 pa = A.start + s * A.direction;
      const double t = std::clamp(t0 + s * wu, 0.0, B.length);
      const Vec3 pb = B.start + t * B.direction;
      const Vec3 gap = pa - pb;
      const double dist = gap.norm();
      const double overlap = reach - dist;
      if (overlap <= 0.0 || dist <= 1e-300) continue;
      AxisPoint& p = q.points[q.count++];
      p.weight = half * kGauss3Weight[g];
      p.overlap = overlap;
      p.normal = gap * (1.0 / dist);
      p.point_a = pa;
      p.point_b = pb;
      p.station_a = a * k + st;
      p.station_b = station_at(model, b, t / B.length);
    }
  }
}

void mesh_quadrature(const Model& model, const SegmentAxis& A, int segment, const TriangleMesh& mesh,
                     const Eigen::Isometry3d& link_pose, std::span<const int> candidates,
                     AxisQuadrature& q) {
  q.count = 0;
  q.deepest = 0.0;
  if (candidates.empty()) return;
  const double R = model.segments.radius[segment];
  const int k = model.stations_per_segment;
  const int samples = 2 * k + 1;  // station ends and midpoints
  const Eigen::Isometry3d local_T_world = link_pose.inverse();
  const Vec3 start_local = local_T_world * A.start;
  const Vec3 dir_local = local_T_world.linear() * A.direction;
  const double h = A.length / (samples - 1);  // m between samples

  // Only triangles within R of the axis can overlap it: if none, there is no contact. The
  // samples then query these few; a sample none of them reaches falls back to all candidates
  // (its overlap is negative either way, but it places the contact edge).
  thread_local std::vector<int> near;
  near.clear();
  const Vec3 end_local = start_local + A.length * dir_local;
  const auto& tri = mesh.triangles();
  const auto& vtx = mesh.vertices();
  for (const int t : candidates) {
    if (mesh.is_degenerate(t)) continue;
    // Conservative: both axis ends farther than R from the triangle's plane, on one side.
    const Vec3& n = mesh.face_normal(t);
    const Vec3& a = vtx[tri[t][0]];
    const double h0 = n.dot(start_local - a), h1 = n.dot(end_local - a);
    if ((h0 > R && h1 > R) || (h0 < -R && h1 < -R)) continue;
    near.push_back(t);
  }
  if (near.empty()) return;

  // Overlap d = R - signed distance, and the normal, at each sample (link frame).
  std::array<double, 2 * 16 + 1> overlap{};
  std::array<Vec3, 2 * 16 + 1> normal, surface;
  auto query = [&](const Vec3& p) {
    MeshPointQuery m = mesh.closest_on_mesh(p, near);
    if (!std::isfinite(m.signed_distance)) m = mesh.closest_on_mesh(p, candidates);
    return m;
  };
  const MeshPointQuery first = query(start_local), last = query(end_local);
  if (on_one_face(mesh, first, last, near)) {
    // Both ends over the inside of one triangle, and every near triangle in its plane (a
    // segment lying on a flat plate): the projection of the whole axis lies in that triangle
    // (it is convex), no near triangle is closer than the plane, so the signed distance is the
    // plane's, linear along the axis, with the face normal and the projection as closest
    // point: exact, from two queries instead of 2k + 1.
    const Vec3& n = mesh.face_normal(first.triangle);
    const Vec3& a = vtx[tri[first.triangle][0]];
    for (int i = 0; i < samples; ++i) {
      const Vec3 p = start_local + (i * h) * dir_local;
      const double height = n.dot(p - a);  // m, signed distance to the face
      overlap[i] = R - height;
      normal[i] = n;
      surface[i] = p - height * n;
    }
  } else {
    for (int i = 0; i < samples; ++i) {
      const MeshPointQuery m =
          i == 0 ? first : (i == samples - 1 ? last : query(start_local + (i * h) * dir_local));
      overlap[i] = R - m.signed_distance;
      normal[i] = m.normal;
      surface[i] = m.point;
    }
  }
  bool any = false;
  for (int i = 0; i < samples; ++i) any = any || overlap[i] > 0.0;
  if (!any) return;
  // d is linear between samples, so its largest value is at a sample (point laws).
  for (int i = 0; i < samples; ++i) q.deepest = std::max(q.deepest, overlap[i]);
  // Normals and surface points to the world once per sample: the pose is affine, so it
  // commutes with the interpolation below (and a rotation with the normalisation).
  const Mat3 rot = link_pose.linear();
  for (int i = 0; i < samples; ++i) {
    normal[i] = rot * normal[i];
    surface[i] = link_pose * surface[i];
  }
  for (int i = 0; i + 1 < samples; ++i) {
    const double d0 = overlap[i], d1 = overlap[i + 1];
    if (d0 <= 0.0 && d1 <= 0.0) continue;
    // The overlapping part of the piece, d linear between the samples.
    double u_lo = 0.0, u_hi = 1.0;
    if (d0 <= 0.0) u_lo = d0 / (d0 - d1);
    if (d1 <= 0.0) u_hi = d0 / (d0 - d1);
    const double u_mid = 0.5 * (u_lo + u_hi), u_half = 0.5 * (u_hi - u_lo);
    for (int g = 0; g < 2; ++g) {
      const double u = u_mid + u_half * kGauss2Node[g];
      const double d = d0 + u * (d1 - d0);
      if (d <= 0.0) continue;
      Vec3 n = normal[i];  // unit; on one face both samples have the same normal
      if (normal[i + 1] != normal[i]) {
        n = (1.0 - u) * normal[i] + u * normal[i + 1];
        const double nn = n.norm();
        if (nn <= 1e-300) continue;
        n /= nn;
      }
      const double s = (i + u) * h;
      AxisPoint& p = q.points[q.count++];
      p.weight = u_half * h;
      p.overlap = d;
      p.normal = n;
      p.point_a = A.start + s * A.direction;
      p.point_b = (1.0 - u) * surface[i] + u * surface[i + 1];
      p.station_a = station_at(model, segment, s / A.length);
      p.station_b = -1;
    }
  }
}

}  // namespace stemsim
