// Stem-pair line quadrature (axis_quadrature.hpp: both axes at half weight, capsule end caps,
// the end-contact law end to end) and the segment axes of a step.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "contact/end_bearing.hpp"
#include "contact_stage/axis_pieces.hpp"
#include "contact_stage/axis_quadrature.hpp"
#include "core/parallel.hpp"

namespace stemsim {

namespace {

using axis_pieces::clip_quadratic;
using axis_pieces::for_each_gauss_point;
using axis_pieces::mark_outside_nodes;
using axis_pieces::quadratic_argmin;
using axis_pieces::quadratic_min;

/// A free stem end of one segment of a pair, seen from the partner segment.
struct PairEnd {
  bool present = false;  // a free stem end within reach of the partner segment
  Vec3 point = Vec3::Zero();    // m, world: the end of the axis
  Vec3 outward = Vec3::Zero();  // unit, world: the axis direction out of the stem there
  double deep = 0.0;    // m, overlap of its cap with the partner capsule (reach - distance)
  double c = 0.0;       // -outward . N: 1 end-on into the partner, 0 lying along it
  Vec3 normal = Vec3::Zero();   // unit N, from the closest point of the partner's axis to the end
};

/// The rates of an end E = C_x + r_E of owner X (outward u) at distance |g| along N from the
/// foot F on axis Y (F = Y.start + t u_y; `on_axis`: the foot inside Y, else at Y's end),
/// g = E - F, N = g / |g|:
///   c = -u . N:   dc/dt = -N . du/dt - a . dg/dt,  a = (u - (u . N) N) / |g|
///                 (dN/dt = (I - N N^T) dg/dt / |g|),
///   overlap R_x + R_y - |g|:   d/dt = -N . dg/dt,
/// with du/dt = w x u, dE/dt = v + w x r_E. For any b, b . dg/dt at a foot inside Y, which
/// slides along it (g = P (E - Y.start), P = I - u_y u_y^T, r = E - Y.start):
///   b . dg/dt = b' . dE/dt - b' . dY.start/dt - (b . u_y)(r . du_y/dt) - t b . du_y/dt,  b' = P b,
/// du_y/dt = w' x u_y; at Y's end F moves with Y: b . dg/dt = b . (dE/dt - v' - w' x (F - C_y)).
CapEndRate cap_end_rate(const SegmentAxis& X, const SegmentAxis& Y, const Vec3& end, const Vec3& outward,
                        const Vec3& normal, double dist, double t, bool on_axis) {
  const Vec3 centre_x = X.start + 0.5 * X.length * X.direction;
  const Vec3 centre_y = Y.start + 0.5 * Y.length * Y.direction;
  auto gap_rate = [&](const Vec3& b) {
    GeometryRate g;
    const Vec3 bp = on_axis ? Vec3(b - b.dot(Y.direction) * Y.direction) : b;
    g.v_own = bp;
    g.w_own = (end - centre_x).cross(bp);
    g.v_other = -bp;
    if (on_axis) {
      g.w_other = -(Y.start - centre_y).cross(bp) - b.dot(Y.direction) * Y.direction.cross(end - Y.start) -
                  t * Y.direction.cross(b);
    } else {
      g.w_other = -(Y.start + t * Y.direction - centre_y).cross(b);
    }
    return g;
  };
  CapEndRate rate;
  const Vec3 a = (outward - outward.dot(normal) * normal) / dist;
  const GeometryRate ga = gap_rate(a), gn = gap_rate(normal);
  rate.cos_rate = {-ga.v_own, -outward.cross(normal) - ga.w_own, -ga.v_other, -ga.w_other};
  rate.deep_rate = {-gn.v_own, -gn.w_own, -gn.v_other, -gn.w_other};
  return rate;
}

/// The free ends of segment x against segment y's capsule (index 0: s = 0, 1: s = l), and the
/// rates of those with c > 0 into rates[0], rates[1] (the others: present = false);
/// `owner_side`: 0 if x is the pair's segment a.
std::array<PairEnd, 2> pair_ends(const Model& model, const SegmentAxis& X, const SegmentAxis& Y,
                                 int x, double reach, std::uint8_t owner_side, CapEndRate* rates) {
  std::array<PairEnd, 2> ends;
  const std::uint8_t free_bits = model.segments.free_ends[x];
  for (int e = 0; e < 2; ++e) {
    rates[e].present = false;
    if (!(free_bits & (1u << e))) continue;
    PairEnd& end = ends[e];
    end.point = e == 0 ? X.start : Vec3(X.start + X.length * X.direction);
    end.outward = e == 0 ? Vec3(-X.direction) : X.direction;
    const double t_raw = (end.point - Y.start).dot(Y.direction);
    const double t = std::clamp(t_raw, 0.0, Y.length);
    const Vec3 gap = end.point - (Y.start + t * Y.direction);
    const double dist = gap.norm();
    if (dist >= reach || dist <= 1e-300) continue;
    end.present = true;
    end.deep = reach - dist;
    end.normal = gap / dist;
    end.c = std::max(0.0, -end.outward.dot(end.normal));
    if (end.c > 0.0) {
      rates[e] = cap_end_rate(X, Y, end.point, end.outward, end.normal, dist, t,
                              t_raw > 0.0 && t_raw < Y.length);
      rates[e].present = true;
      rates[e].owner_side = owner_side;
      rates[e].c = end.c;
    }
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
  int deepest_piece = -1;
  double deepest_s = 0.0;  // m, where on x the run is deepest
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
    const double s_min = quadratic_argmin(pc.A, pc.B, pc.C, a, b);
    const double piece_min = (pc.A * s_min + 2.0 * pc.B) * s_min + pc.C + reach * reach;
    if (piece_min < deepest_sq) {
      deepest_sq = piece_min;
      deepest_piece = i;
      deepest_s = s_min;
    }
  }
  if (!(hi > lo)) return;
  const double run_deepest = reach - std::sqrt(std::max(0.0, deepest_sq));  // m
  q.deepest = std::max(q.deepest, run_deepest);

  // x's own free end pushed into y: this run's share of the contact (see the header).
  double share = 1.0;
  int share_end = -1;
  double share_rho = 0.0;
  for (int k = 0; k < 2; ++k) {
    const PairEnd& e = ends_x[k];
    if (!e.present || run_deepest <= 0.0) continue;
    const double rho = std::clamp(e.deep / run_deepest, 0.0, 1.0);
    if (1.0 - e.c * e.c * rho < share) {
      share = 1.0 - e.c * e.c * rho;
      share_end = k;
      share_rho = rho;
    }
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
  if (share_end >= 0) {
    // The share's geometry (axis_quadrature.hpp): the deepest overlap reach - |p - f| at the
    // run's closest approach p = x(s_d), f its closest point on y, moves at
    // -n . (v_x(p) - v_y(f)), n = (p - f) / |p - f| (the closest points held: the distance is
    // minimal there).
    run.share_end = side == 0 ? share_end : 2 + share_end;
    q.any_share = true;
    run.share_rho = share_rho;
    run.rho_capped = ends_x[share_end].deep >= run_deepest;
    run.share_deepest = run_deepest;
    const Vec3 p = X.start + deepest_s * X.direction;
    const Vec3 f = deepest_piece == 0   ? Y.start
                   : deepest_piece == 2 ? Vec3(Y.start + Y.length * Y.direction)
                                        : Vec3(Y.start + std::clamp(t0 + deepest_s * wu, 0.0, Y.length) * Y.direction);
    const Vec3 gap = p - f;
    const double dist = gap.norm();
    if (dist > 1e-300) {
      const Vec3 n = gap / dist;
      const Vec3 centre_x = X.start + 0.5 * X.length * X.direction;
      const Vec3 centre_y = Y.start + 0.5 * Y.length * Y.direction;
      run.deepest_rate = {-n, -(p - centre_x).cross(n), n, (f - centre_y).cross(n)};
    }
  }
  const auto run_index = static_cast<std::uint8_t>(q.run_count++);
  // Quadrature piece by piece (a cap point and an on-segment point differ in weight and law:
  // no quadrature piece straddles the boundary, so the integral stays continuous as it moves).
  for (int i = 1; i < span_count; ++i)  // insertion sort of at most three spans
    for (int j = i; j > 0 && spans[j].first < spans[j - 1].first; --j) std::swap(spans[j], spans[j - 1]);
  const HistoryGrid grid_x = history_grid(model, x), grid_y = history_grid(model, y);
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
    std::uint8_t cap_end = AxisPoint::kNoEnd;
    if (cap >= 0) {
      // (sin^2 theta + c^2) / 2 with theta the angle between the axes (header): a cap lying
      // across x at half weight like any crossing, end-on at full weight, an end lying along x
      // (parallel) not at all: a stem's cut end does not reach past its length.
      const double c = ends_y[cap].present ? ends_y[cap].c : 0.0;
      factor = A2 + c * c;
      rigid = c * c;
      t_history = t;
      // The end's index in q.cap_ends: a's ends 0, 1, b's 2, 3 (x = a on side 0).
      cap_end = static_cast<std::uint8_t>(side == 0 ? 2 + cap : cap);
      q.any_cap_point = true;
    }
    AxisPoint& pt = q.points[q.count++];
    pt.weight = 0.5 * weight * share * factor;  // every point is integrated along both axes
    pt.overlap = overlap;
    pt.s = s;
    pt.run = run_index;
    pt.rigid_partner = rigid;
    pt.history_share = std::min(1.0, factor);
    pt.cap_end = cap_end;
    pt.cap_base_weight = 0.5 * weight * share;
    pt.end_stiffness = 0.0;
    if (side == 0) {
      pt.normal = gap * (1.0 / dist);
      pt.point_a = p;
      pt.point_b = pb;
      pt.hist_a = grid_x.at(s);
      pt.hist_b = grid_y.at(t_history);
    } else {
      pt.normal = gap * (-1.0 / dist);
      pt.point_a = pb;
      pt.point_b = p;
      pt.hist_a = grid_y.at(t_history);
      pt.hist_b = grid_x.at(s);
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
  for (CapEndRate& end : q.cap_ends) end.present = false;
  if (any_free) {
    ends_a = pair_ends(model, A, B, a, reach, 0, &q.cap_ends[0]);
    ends_b = pair_ends(model, B, A, b, reach, 1, &q.cap_ends[2]);
  }
  q.axis_cos = A.direction.dot(B.direction);
  q.axis_cross = A.direction.cross(B.direction);
  stem_pair_run(model, axes, a, b, 0, ends_a, ends_b, q);
  stem_pair_run(model, axes, b, a, 1, ends_b, ends_a, q);
  for (const PairEnd& ea : ends_a) {
    if (!ea.present) continue;
    for (const PairEnd& eb : ends_b)
      if (eb.present) end_to_end_point(model, a, b, ea, eb, q);
  }
}

}  // namespace stemsim
