#include "contact_stage/axis_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "contact/end_bearing.hpp"
#include "core/parallel.hpp"

namespace stemsim {

namespace {

// Gauss–Legendre on [-1, 1], 2 points (exact for cubics).
constexpr std::array<double, 2> kGauss2Node = {-0.5773502691896258, 0.5773502691896258};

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

/// min over s in [lo, hi] of A s^2 + 2 B s + C (A >= 0).
double quadratic_min(double A, double B, double C, double lo, double hi) {
  auto value = [&](double s) { return (A * s + 2.0 * B) * s + C; };
  double best = std::min(value(lo), value(hi));
  if (A > 1e-18) {
    const double s = -B / A;
    if (s > lo && s < hi) best = std::min(best, value(s));
  }
  return best;
}

/// The pieces of [lo, hi] between the history nodes of `segment` (and lo, hi), each with its
/// 2-point Gauss nodes (the midpoint where the overlap is linear): calls emit(s, weight) in
/// increasing s.
template <class Emit>
void for_each_gauss_point(const Model& model, int segment, double lo, double hi, Emit&& emit,
                          bool linear_overlap = false) {
  const int k = model.stations_per_segment;
  const double spacing = 2.0 * model.segments.half_length[segment] / k;  // m between nodes
  // Node j sits at (j + 1/2) spacing; the first node above lo:
  int j = static_cast<int>(std::floor(lo / spacing - 0.5)) + 1;
  double a = lo;
  while (a < hi) {
    double b = hi;
    if (j < k) b = std::min(hi, (j + 0.5) * spacing);
    if (b <= a) {  // node at (or before) a
      ++j;
      continue;
    }
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    if (linear_overlap) {
      // Overlap and interpolated history both linear on the piece: the midpoint rule is exact
      // for the linear part of the integrand and its error, h^3/24 f'', is below rounding for
      // the slowly curving laws across a fraction of a millimetre.
      emit(mid, 2.0 * half);
    } else {
      for (const double node : kGauss2Node) emit(mid + half * node, half);
    }
    a = b;
    ++j;
  }
}

/// The node just below lo and just above hi (local indices, may lie in a neighbour segment),
/// with the signed overlap `overlap_at(s)` there (negative past a contact edge), so that every
/// point of the run lies between written nodes.
template <class OverlapAt>
void mark_outside_nodes(const Model& model, AxisRun& run, OverlapAt&& overlap_at) {
  const int k = model.stations_per_segment;
  const double spacing = 2.0 * model.segments.half_length[run.segment] / k;
  {
    const int j = static_cast<int>(std::ceil(run.lo / spacing - 0.5)) - 1;
    const double s = (j + 0.5) * spacing;
    run.lo_out_node = s < run.lo ? node_station(model, run.segment, j) : -1;
    if (run.lo_out_node >= 0) run.lo_out_overlap = overlap_at(s);
  }
  {
    const int j = static_cast<int>(std::floor(run.hi / spacing - 0.5)) + 1;
    const double s = (j + 0.5) * spacing;
    run.hi_out_node = s > run.hi ? node_station(model, run.segment, j) : -1;
    if (run.hi_out_node >= 0) run.hi_out_overlap = overlap_at(s);
  }
}

/// A free stem end of one segment of a pair, seen from the partner segment.
struct PairEnd {
  bool present = false;  // a free stem end within reach of the partner segment
  Vec3 point = Vec3::Zero();    // m, world: the end of the axis
  Vec3 outward = Vec3::Zero();  // unit, world: the axis direction out of the stem there
  double deep = 0.0;    // m, overlap of its cap with the partner capsule (reach - distance)
  double c = 0.0;       // -outward . N: 1 end-on into the partner, 0 lying along it
  Vec3 normal = Vec3::Zero();   // unit N, from the closest point of the partner's axis to the end
};

/// The free ends of segment x against segment y's capsule (index 0: s = 0, 1: s = l).
std::array<PairEnd, 2> pair_ends(const Model& model, const SegmentAxis& X, const SegmentAxis& Y,
                                 int x, double reach) {
  std::array<PairEnd, 2> ends;
  const std::uint8_t free_bits = model.segments.free_ends[x];
  for (int e = 0; e < 2; ++e) {
    if (!(free_bits & (1u << e))) continue;
    PairEnd& end = ends[e];
    end.point = e == 0 ? X.start : Vec3(X.start + X.length * X.direction);
    end.outward = e == 0 ? Vec3(-X.direction) : X.direction;
    const double t = std::clamp((end.point - Y.start).dot(Y.direction), 0.0, Y.length);
    const Vec3 gap = end.point - (Y.start + t * Y.direction);
    const double dist = gap.norm();
    if (dist >= reach || dist <= 1e-300) continue;
    end.present = true;
    end.deep = reach - dist;
    end.normal = gap / dist;
    end.c = std::max(0.0, -end.outward.dot(end.normal));
  }
  return ends;
}

/// One stem-pair run: along x's axis against partner y (see the header). side 0: x = a.
/// ends_x / ends_y: the pair's free ends (pair_ends).
void stem_pair_run(const Model& model, const std::vector<SegmentAxis>& axes, int x, int y, int side,
                   const std::array<PairEnd, 2>& ends_x, const std::array<PairEnd, 2>& ends_y,
                   AxisQuadrature& q) {
  const SegmentAxis& X = axes[x];
  const SegmentAxis& Y = axes[y];
  const double reach = model.segments.radius[x] + model.segments.radius[y];  // m
  const Vec3 r0 = X.start - Y.start;
  const double wu = X.direction.dot(Y.direction);
  const double t0 = r0.dot(Y.direction);
  const Vec3 r_perp = r0 - t0 * Y.direction;
  const Vec3 w_perp = X.direction - wu * Y.direction;
  const double A2 = w_perp.squaredNorm(), B2 = r_perp.dot(w_perp);
  const double C2 = r_perp.squaredNorm() - reach * reach;
  const std::uint8_t y_free = model.segments.free_ends[y];

  // The axis of x in three pieces by where the foot t(s) = t0 + s wu on y's line falls: before
  // y's start, on y, past y's end. On y: the distance to y's line (quadratic); past a free end:
  // the distance to that end (its cap, quadratic); past an inner joint: nothing (the chain's
  // next segment). The capsule distance is convex in s, so the pieces within reach are
  // adjacent: the run is one interval.
  struct Piece {
    double lo, hi;
    double A, B, C;  // |p(s) - partner|^2 - reach^2 = A s^2 + 2 B s + C
    bool allowed;
  };
  std::array<Piece, 3> pieces{};
  {
    double s_start = -std::numeric_limits<double>::infinity(), s_end = s_start;  // t = 0, t = l_y
    const double inf = std::numeric_limits<double>::infinity();
    double before_lo, before_hi, on_lo, on_hi, past_lo, past_hi;
    if (std::abs(wu) > 1e-15) {
      s_start = -t0 / wu;
      s_end = (Y.length - t0) / wu;
      if (wu > 0.0) {
        before_lo = -inf, before_hi = s_start, on_lo = s_start, on_hi = s_end, past_lo = s_end, past_hi = inf;
      } else {
        before_lo = s_start, before_hi = inf, on_lo = s_end, on_hi = s_start, past_lo = -inf, past_hi = s_end;
      }
    } else {
      // Perpendicular axes: the foot is the same for every s.
      const bool before = t0 < 0.0, past = t0 > Y.length;
      before_lo = before ? -inf : inf, before_hi = before ? inf : -inf;
      past_lo = past ? -inf : inf, past_hi = past ? inf : -inf;
      on_lo = !before && !past ? -inf : inf, on_hi = !before && !past ? inf : -inf;
    }
    auto cap = [&](const Vec3& e) {
      const Vec3 d = X.start - e;
      return std::array<double, 3>{1.0, d.dot(X.direction), d.squaredNorm() - reach * reach};
    };
    const auto c0 = cap(Y.start), c1 = cap(Y.start + Y.length * Y.direction);
    // A cap takes part where its weight (sin^2 theta + c^2) / 2 is not nil (see the points).
    auto cap_counts = [&](int e) {
      const double c = ends_y[e].present ? ends_y[e].c : 0.0;
      return (y_free & (1u << e)) != 0 && A2 + c * c > 1e-12;
    };
    pieces[0] = {before_lo, before_hi, c0[0], c0[1], c0[2], cap_counts(0)};
    pieces[1] = {on_lo, on_hi, A2, B2, C2, true};
    pieces[2] = {past_lo, past_hi, c1[0], c1[1], c1[2], cap_counts(1)};
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, deepest_sq = std::numeric_limits<double>::infinity();
  std::array<std::pair<double, double>, 3> spans{};  // the pieces within reach, [a, b]
  int span_count = 0;
  for (int i = 0; i < 3; ++i) {
    const Piece& pc = pieces[i];
    if (!pc.allowed) continue;
    double a = std::max(0.0, pc.lo), b = std::min(X.length, pc.hi);
    // A sliver (parallel segments whose feet only meet at a shared end, up to rounding) is no
    // contact: its points would have ~0 weight but still write the full overlap into history.
    if (b - a <= 1e-9 * X.length || !clip_quadratic(pc.A, pc.B, pc.C, a, b)) continue;
    spans[span_count++] = {a, b};
    lo = std::min(lo, a);
    hi = std::max(hi, b);
    deepest_sq = std::min(deepest_sq, quadratic_min(pc.A, pc.B, pc.C, a, b) + reach * reach);
  }
  if (!(hi > lo)) return;
  const double run_deepest = reach - std::sqrt(std::max(0.0, deepest_sq));  // m
  q.deepest = std::max(q.deepest, run_deepest);

  // x's own free end pushed into y: this run's share of the contact (see the header).
  double share = 1.0;
  for (const PairEnd& e : ends_x) {
    if (!e.present || run_deepest <= 0.0) continue;
    const double rho = std::clamp(e.deep / run_deepest, 0.0, 1.0);
    share = std::min(share, 1.0 - e.c * e.c * rho);
  }
  if (share <= 0.0) return;

  // The partner's history is read at the point corresponding to s on its own axis: at the same
  // distance from the closest approach of the two lines (s*, t*), on the side the axes run to
  // together, t = t* + sign(u_x . u_y) (s - s*). Parallel axes: the foot itself. A crossing
  // chord thus meets the partner's own chord point by point (the deepest part of one stem
  // faces the deepest of the other), not the partner's single section under the crossing.
  // Cap points read the partner's history at its end.
  const bool parallel = A2 <= 1e-12;
  const double s_star = parallel ? 0.0 : -B2 / A2;
  const double t_star = t0 + s_star * wu;
  const double mirror = wu >= 0.0 ? 1.0 : -1.0;
  AxisRun& run = q.runs[q.run_count];
  run = AxisRun{};
  run.side = static_cast<std::uint8_t>(side);
  run.segment = x;
  run.first = q.count;
  run.lo = lo;
  run.hi = hi;
  run.share = share;
  const auto run_index = static_cast<std::uint8_t>(q.run_count++);
  // Quadrature piece by piece (a cap point and an on-segment point differ in weight and law:
  // no quadrature piece straddles the boundary, so the integral stays continuous as it moves).
  for (int i = 1; i < span_count; ++i)  // insertion sort of at most three spans
    for (int j = i; j > 0 && spans[j].first < spans[j - 1].first; --j) std::swap(spans[j], spans[j - 1]);
  auto emit = [&](double s, double weight) {
    if (q.count >= AxisQuadrature::kMaxPoints) return;
    const Vec3 p = X.start + s * X.direction;
    const double t_raw = t0 + s * wu;
    int cap = -1;  // the end of y whose cap this point faces
    if (t_raw < 0.0) cap = 0;
    if (t_raw > Y.length) cap = 1;
    if (cap >= 0 && !pieces[cap == 0 ? 0 : 2].allowed) return;
    const double t = std::clamp(t_raw, 0.0, Y.length);
    const Vec3 pb = Y.start + t * Y.direction;
    const Vec3 gap = p - pb;
    const double dist = gap.norm();
    const double overlap = reach - dist;
    if (overlap <= 0.0 || dist <= 1e-300) return;
    double t_history = parallel ? t0 + s * wu : t_star + mirror * (s - s_star);
    double factor = 1.0, rigid = 0.0;  // weight factor, the partner's rigid share
    if (cap >= 0) {
      // (sin^2 theta + c^2) / 2 with theta the angle between the axes (header): a cap lying
      // across x at half weight like any crossing, end-on at full weight, an end lying along x
      // (parallel) not at all: a stem's cut end does not reach past its length.
      const double c = ends_y[cap].present ? ends_y[cap].c : 0.0;
      factor = A2 + c * c;
      rigid = c * c;
      t_history = t;
    }
    AxisPoint& pt = q.points[q.count++];
    pt.weight = 0.5 * weight * share * factor;  // every point is integrated along both axes
    pt.overlap = overlap;
    pt.s = s;
    pt.run = run_index;
    pt.rigid_partner = rigid;
    pt.history_share = std::min(1.0, factor);
    pt.end_stiffness = 0.0;
    if (side == 0) {
      pt.normal = gap * (1.0 / dist);
      pt.point_a = p;
      pt.point_b = pb;
      pt.hist_a = history_at(model, x, s);
      pt.hist_b = history_at(model, y, t_history);
    } else {
      pt.normal = gap * (-1.0 / dist);
      pt.point_a = pb;
      pt.point_b = p;
      pt.hist_a = history_at(model, y, t_history);
      pt.hist_b = history_at(model, x, s);
    }
  };
  for (int i = 0; i < span_count; ++i) for_each_gauss_point(model, x, spans[i].first, spans[i].second, emit);
  run.last = q.count;
  if (run.last == run.first) {
    --q.run_count;
    return;
  }
  // Edges: where the overlap with the partner segment (closed, caps included) vanishes; a run
  // end cut by the segment's end or by the partner's inner joint is no edge.
  auto overlap_at = [&](double s) {
    const Vec3 p = X.start + s * X.direction;
    const double t = std::clamp((p - Y.start).dot(Y.direction), 0.0, Y.length);
    return reach - (p - (Y.start + t * Y.direction)).norm();
  };
  run.lo_edge = overlap_at(run.lo) <= 1e-9 * reach;
  run.hi_edge = overlap_at(run.hi) <= 1e-9 * reach;
  mark_outside_nodes(model, run, overlap_at);
}

/// The end-contact point of two free ends within reach of each other (README "Contact laws").
void end_to_end_point(const Model& model, int a, int b, const PairEnd& ea, const PairEnd& eb,
                      AxisQuadrature& q) {
  if (q.count >= AxisQuadrature::kMaxPoints) return;
  const double reach = model.segments.radius[a] + model.segments.radius[b];
  const Vec3 gap = ea.point - eb.point;
  const double dist = gap.norm();
  if (dist >= reach || dist <= 1e-300) return;
  const Vec3 n = gap / dist;  // pushes a away
  const double w = end_on_weight(std::max(0.0, -ea.outward.dot(n))) *
                   end_on_weight(std::max(0.0, eb.outward.dot(n)));
  const double k = w * ends_in_series(model.segments.end_stiffness[a], model.segments.end_stiffness[b]);
  if (k <= 0.0) return;
  AxisPoint& pt = q.points[q.count++];
  pt = AxisPoint{};
  pt.weight = 1.0;
  pt.overlap = reach - dist;
  pt.normal = n;
  pt.point_a = ea.point;
  pt.point_b = eb.point;
  pt.hist_b.lo = -1;
  pt.end_stiffness = k;
  pt.run = AxisPoint::kNoRun;
  q.deepest = std::max(q.deepest, pt.overlap);
}

/// 2-D cross product (z of a x b) of plane coordinates.
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// True when the closed segments p0-p1 and q0-q1 (plane coordinates) touch or cross.
bool segments_touch(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                    const Eigen::Vector2d& q1) {
  const Eigen::Vector2d r = p1 - p0, t = q1 - q0;
  const double o1 = cross2(r, q0 - p0), o2 = cross2(r, q1 - p0);
  const double o3 = cross2(t, p0 - q0), o4 = cross2(t, p1 - q0);
  if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) &&
      ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0)))
    return true;
  // Collinear or touching at an end: the bounding boxes decide (conservative: touching counts).
  auto within = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return c.x() >= std::min(a.x(), b.x()) && c.x() <= std::max(a.x(), b.x()) &&
           c.y() >= std::min(a.y(), b.y()) && c.y() <= std::max(a.y(), b.y());
  };
  return (o1 == 0.0 && within(p0, p1, q0)) || (o2 == 0.0 && within(p0, p1, q1)) ||
         (o3 == 0.0 && within(q0, q1, p0)) || (o4 == 0.0 && within(q0, q1, p1));
}

/// The plane's triangle when the axis p0-p1 lies over one flat region of the mesh: every near
/// triangle lies in one plane (normals and offsets equal to rounding), the projection of p0 lies
/// in one of them (closed), and the projected axis crosses no border of their union (an edge whose
/// other face is not one of them). Then the projection of the whole axis lies in the union and
/// no near triangle is closer than the plane: the signed distance is the plane's, exactly.
/// -1 otherwise (the general path decides).
int flat_region(const TriangleMesh& mesh, const Vec3& p0, const Vec3& p1, const std::vector<int>& near) {
  constexpr double kParallel = 1e-12;  // 1 - cos of the angle between normals
  constexpr double kOffset = 1e-12;    // m, between planes
  const int base = near.front();
  const Vec3& n = mesh.face_normal(base);
  const auto& vtx = mesh.vertices();
  const auto& tri = mesh.triangles();
  const Vec3& origin = vtx[tri[base][0]];
  for (const int t : near) {
    if (t == base) continue;
    if (mesh.face_normal(t).dot(n) < 1.0 - kParallel) return -1;
    if (std::abs(n.dot(vtx[tri[t][0]] - origin)) > kOffset) return -1;
  }
  // Plane coordinates.
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  auto flat = [&](const Vec3& x) { return Eigen::Vector2d(u.dot(x - origin), v.dot(x - origin)); };
  const Eigen::Vector2d a = flat(p0), b = flat(p1);
  bool start_inside = false;
  for (const int t : near) {
    const Eigen::Vector2d t0 = flat(vtx[tri[t][0]]), t1 = flat(vtx[tri[t][1]]), t2 = flat(vtx[tri[t][2]]);
    // Counter-clockwise seen along n: inside or on every edge (a start on the region's border is
    // caught by the border test below).
    if (cross2(t1 - t0, a - t0) >= 0.0 && cross2(t2 - t1, a - t1) >= 0.0 && cross2(t0 - t2, a - t2) >= 0.0) {
      start_inside = true;
      break;
    }
  }
  if (!start_inside) return -1;
  thread_local std::vector<int> sorted;
  sorted.assign(near.begin(), near.end());
  std::sort(sorted.begin(), sorted.end());
  auto is_near = [&](int face) { return std::binary_search(sorted.begin(), sorted.end(), face); };
  for (const int t : near) {
    for (int k = 0; k < 3; ++k) {
      const MeshEdge& e = mesh.edge(mesh.edge_of(t, k));
      const int other = e.faces[0] == t ? e.faces[1] : e.faces[0];
      if (e.face_count == 2 && other >= 0 && is_near(other)) continue;  // inside the region
      if (segments_touch(a, b, flat(vtx[e.vertices[0]]), flat(vtx[e.vertices[1]]))) return -1;
    }
  }
  return base;
}

}  // namespace

void compute_segment_axes(const Model& model, const State& state, std::vector<SegmentAxis>& axes) {
  const auto n = static_cast<long>(model.segments.size());
  axes.resize(n);
  parallel_for(n, [&](long s) {
    const Vec3 dir = state.orientation[s] * Vec3::UnitX();
    const double h = model.segments.half_length[s];
    axes[s] = {state.position[s] - h * dir, dir, 2.0 * h};
  });
}

void stem_pair_quadrature(const Model& model, const std::vector<SegmentAxis>& axes, int a, int b,
                          AxisQuadrature& q) {
  q.clear();
  const SegmentAxis& A = axes[a];
  const SegmentAxis& B = axes[b];
  const double reach = model.segments.radius[a] + model.segments.radius[b];  // m
  {
    // Bounding spheres: two axis points within reach of each other put the centres within
    // both half lengths plus the reach, so beyond that there is no contact (most candidate
    // pairs leave here).
    const Vec3 centre_gap = A.start - B.start + 0.5 * (A.length * A.direction - B.length * B.direction);
    const double bound = 0.5 * (A.length + B.length) + reach;
    if (centre_gap.squaredNorm() >= bound * bound) return;
  }
  const bool any_free = (model.segments.free_ends[a] | model.segments.free_ends[b]) != 0;
  std::array<PairEnd, 2> ends_a{}, ends_b{};
  if (any_free) {
    ends_a = pair_ends(model, A, B, a, reach);
    ends_b = pair_ends(model, B, A, b, reach);
  }
  stem_pair_run(model, axes, a, b, 0, ends_a, ends_b, q);
  stem_pair_run(model, axes, b, a, 1, ends_b, ends_a, q);
  for (const PairEnd& ea : ends_a) {
    if (!ea.present) continue;
    for (const PairEnd& eb : ends_b)
      if (eb.present) end_to_end_point(model, a, b, ea, eb, q);
  }
}

void mesh_quadrature(const Model& model, const SegmentAxis& A, int segment, const TriangleMesh& mesh,
                     const Eigen::Isometry3d& link_pose, std::span<const int> candidates,
                     AxisQuadrature& q) {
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
  thread_local std::vector<int> near;
  near.clear();
  const Vec3 end_local = start_local + A.length * dir_local;
  const auto& tri = mesh.triangles();
  const auto& vtx = mesh.vertices();
  const Vec3 reach_lo = start_local.cwiseMin(end_local) - Vec3::Constant(R);
  const Vec3 reach_hi = start_local.cwiseMax(end_local) + Vec3::Constant(R);
  for (const int t : candidates) {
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
  if (near.empty()) return;
  auto query = [&](double s) {
    const Vec3 p = start_local + s * dir_local;
    MeshPointQuery m = mesh.closest_on_mesh(p, near);
    if (!std::isfinite(m.signed_distance)) m = mesh.closest_on_mesh(p, candidates);
    return m;
  };
  const Mat3 rot = link_pose.linear();
  AxisRun& run = q.runs[0];
  run.side = 0;
  run.segment = segment;
  run.first = 0;
  int current = 0;  // the run the points go to
  auto add_point = [&](double s, double weight, double overlap, const Vec3& normal_local,
                       const Vec3& surface_local) {
    if (overlap <= 0.0 || q.count >= AxisQuadrature::kMaxPoints) return;
    AxisPoint& p = q.points[q.count++];
    p.weight = weight;
    p.overlap = overlap;
    p.normal = rot * normal_local;
    p.point_a = A.start + s * A.direction;
    p.point_b = link_pose * surface_local;
    p.hist_a = history_at(model, segment, s);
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

  if (const int plane = flat_region(mesh, start_local, end_local, near); plane >= 0) {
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
