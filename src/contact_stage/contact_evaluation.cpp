#include "contact_stage/contact_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/friction.hpp"
#include "contact/series_split.hpp"
#include "model/machine_model.hpp"

namespace stemsim {

namespace {

/// Elastic normal force sums over the quadrature points.
struct NormalSums {
  double force = 0.0;      // N, sum of the point forces
  double stiffness = 0.0;  // N/m
  double energy = 0.0;     // J
  // N/m, the stiffness the contact would unload with (PlasticCurveSet::elastic_slope; only
  // computed for a spring friction, which takes its k_t from it).
  double elastic_stiffness = 0.0;
  // Stem-pair cap blend: dU/dc of each free end in reach (q.cap_ends) and dU/d(sin^2 theta),
  // J, for the forces of the blend's geometry (CapEndRate).
  std::array<double, 4> energy_per_cap_cos{};
  double energy_per_sin2 = 0.0;
  std::array<double, AxisQuadrature::kMaxRuns> run_energy{};  // J, of each run's points
};

/// One side's curve branch under the history read at a point, looked up again only when the
/// history there differs from the previous point's (neighbouring points often share it).
struct PointBranch {
  double d_max = -1.0;
  bool damaged = false;
  const PlasticCurveSet* curves = nullptr;
  PlasticCurveSet::Branch branch;
  double zero_limit = 0.0;  // m, curves->zero_force_limit(branch)
  void at(const State& state, const PlasticLaw& law, const HistoryAt& h) {
    const double d = h.d_max(state);
    const bool dam = h.damaged(state);
    if (curves != nullptr && d == d_max && dam == damaged) return;
    d_max = d;
    damaged = dam;
    curves = &law.curves(dam);
    branch = curves->branch(d);
    zero_limit = curves->zero_force_limit(branch);
  }
};

/// History node candidates of one run: the run's own deformation profile (its points, with 0
/// at a contact edge and the nearest point's value at a cut end) interpolated linearly at the
/// history nodes of its segment inside the run. For the concave profiles of crossings, curved
/// parts and tilts the interpolant lies below the profile, so a node never records more than
/// its location reached. Every node inside the run is a candidate (a run's own value keeps
/// the support candidates of other runs off the node, apply_history); the nodes just past the
/// ends only where they raise it.
void write_run_history(const Model& model, const State& state, const AxisQuadrature& q,
                       const AxisRun& run, const std::array<double, AxisQuadrature::kMaxPoints>& own,
                       const PairLaw& law, int partner, std::vector<HistoryCandidate>& history) {
  if (run.last <= run.first) return;
  const int k = model.stations_per_segment;
  const double spacing = 2.0 * model.segments.half_length[run.segment] / k;
  const int j_first = std::max(0, static_cast<int>(std::ceil(run.lo / spacing - 0.5)));
  const int j_last = std::min(k - 1, static_cast<int>(std::floor(run.hi / spacing - 0.5)));
  int i = run.first;  // first point at or after the node
  for (int j = j_first; j <= j_last; ++j) {
    const double sj = (j + 0.5) * spacing;
    if (sj < run.lo || sj > run.hi) continue;
    while (i < run.last && q.points[i].s < sj) ++i;
    double d = 0.0;
    if (i == run.first) {  // before the first point
      const double s0 = q.points[i].s;
      d = run.lo_edge && s0 > run.lo ? own[i] * (sj - run.lo) / (s0 - run.lo) : own[i];
    } else if (i == run.last) {  // after the last point
      const int l = run.last - 1;
      const double s1 = q.points[l].s;
      d = run.hi_edge && run.hi > s1 ? own[l] * (run.hi - sj) / (run.hi - s1) : own[l];
    } else {
      const double s0 = q.points[i - 1].s, s1 = q.points[i].s;
      const double u = s1 > s0 ? (sj - s0) / (s1 - s0) : 1.0;
      d = (1.0 - u) * own[i - 1] + u * own[i];
    }
    // Every node inside the run, raising or not: a node an own run reaches takes no support
    // candidate (apply_history). A run that shares a stem end's contact with its end-contact
    // law writes its share of the deformation (axis_quadrature.hpp).
    d *= run.share;
    const int station = run.segment * k + j;
    history.push_back({station, d, law.crack_deformation, static_cast<std::int16_t>(partner), 0});
  }
  // The nodes just past the ends: the signed continuation of the profile (negative past an
  // edge), in the share of the deformation the end point has.
  auto outside = [&](int station, double overlap, int edge_point) {
    if (station < 0) return;
    const double p_overlap = q.points[edge_point].overlap;
    const double share = p_overlap > 0.0 ? own[edge_point] / p_overlap : 1.0;
    const double d = share * overlap * run.share;
    // Interpolation support only: it never cracks a location the contact does not reach.
    if (d > state.d_max[station])
      history.push_back({station, d, std::numeric_limits<double>::infinity(),
                         static_cast<std::int16_t>(partner), 1});
  };
  outside(run.lo_out_node, run.lo_out_overlap, run.first);
  outside(run.hi_out_node, run.hi_out_overlap, run.last - 1);
}

NormalSums line_law_forces(const Model& model, const State& state, const PlasticLaw& law_a,
                           const PlasticLaw* law_b, const ContactLaws& laws,
                           const AxisQuadrature& q,
                           std::array<double, AxisQuadrature::kMaxPoints>& point_force,
                           HistoryWrites& history, bool want_elastic) {
  NormalSums sums;
  PointBranch side_a, side_b;
  std::array<double, AxisQuadrature::kMaxPoints> own;  // m, the run's own stem's deformation
  // The side's state for the plastic-work ledger (PlasticWorkLedger::add_points).
  auto record = [&](const PlasticLaw& law, const HistoryAt& at, const PointBranch& side, double d,
                    double length) {
    if (!(d > 0.0) || !(length > 0.0)) return;
    history.points.push_back({&law, at, d, side.d_max, length, 0, side.damaged});
  };
  for (int i = 0; i < q.count; ++i) {
    const AxisPoint& p = q.points[i];
    if (p.end_stiffness > 0.0) {
      // A stem end bearing axially (contact/end_bearing.hpp): F = k delta, a point force.
      point_force[i] = p.end_stiffness * p.overlap;
      sums.force += point_force[i];
      sums.stiffness += p.end_stiffness;
      sums.energy += 0.5 * p.end_stiffness * p.overlap * p.overlap;
      sums.elastic_stiffness += p.end_stiffness;
      own[i] = 0.0;
      continue;
    }
    side_a.at(state, law_a, p.hist_a);
    double f = 0.0, k = 0.0, e = 0.0;  // N/m, N/m^2, J/m
    double k_elastic = 0.0;            // N/m^2 (want_elastic)
    if (law_b == nullptr) {
      // Plate / mesh: the stem takes the whole deformation.
      const PlasticCurveSet::State s = side_a.curves->evaluate(p.overlap, side_a.branch);
      f = s.force;
      k = s.slope;
      e = s.energy;
      if (want_elastic) k_elastic = side_a.curves->elastic_slope(p.overlap, side_a.branch, f, k);
      own[i] = p.overlap;
      record(law_a, p.hist_a, side_a, p.overlap, p.weight);
    } else {
      const bool along_b = q.runs[p.run].side == 1;
      // Stem pair: the overlap is shared in series, f_a(d_a) = f_b(d_b), d_a + d_b = delta;
      // the series stiffness k_a k_b / (k_a + k_b).
      side_b.at(state, *law_b, p.hist_b);
      double d_a = 0.0;
      const double rigid = p.rigid_partner;  // the partner is a stem end bearing axially
      if (split_in_zero_interval(side_a.zero_limit, side_b.zero_limit, p.overlap, d_a)) {
        // Both stems unloaded below where their forces start (crushed stems, mostly): no
        // force, no stiffness, no energy.
        own[i] = along_b ? p.overlap - d_a : d_a;
        if (rigid == 0.0) {
          own[i] *= p.history_share;
          point_force[i] = 0.0;
          continue;
        }
      } else {
        const SeriesSplit split =
            split_overlap(*side_a.curves, side_a.branch, *side_b.curves, side_b.branch, p.overlap);
        f = split.force;
        const double ka = split.state1.slope, kb = split.state2.slope;
        k = (ka > 0.0 && kb > 0.0) ? ka * kb / (ka + kb) : 0.0;
        e = split.state1.energy + split.state2.energy;
        own[i] = along_b ? split.d2 : split.d1;
        const double series_length = (1.0 - p.rigid_partner) * p.weight;
        record(law_a, p.hist_a, side_a, split.d1, series_length);
        record(*law_b, p.hist_b, side_b, split.d2, series_length);
        if (want_elastic) {
          const double ea = side_a.curves->elastic_slope(split.d1, side_a.branch, f, ka);
          const double eb = side_b.curves->elastic_slope(split.d2, side_b.branch, f, kb);
          k_elastic = (ea > 0.0 && eb > 0.0) ? ea * eb / (ea + eb) : 0.0;
        }
      }
      double e_alone = e;  // J/m, the run's own stem taking the whole overlap
      if (rigid > 0.0) {
        // Share c^2 of the point: the run's own stem takes the whole overlap (axis_quadrature.hpp).
        const PointBranch& side = along_b ? side_b : side_a;
        const PlasticCurveSet::State alone = side.curves->evaluate(p.overlap, side.branch);
        e_alone = alone.energy;
        record(along_b ? *law_b : law_a, along_b ? p.hist_b : p.hist_a, side, p.overlap, rigid * p.weight);
        f = (1.0 - rigid) * f + rigid * alone.force;
        k = (1.0 - rigid) * k + rigid * alone.slope;
        if (want_elastic)
          k_elastic = (1.0 - rigid) * k_elastic +
                      rigid * side.curves->elastic_slope(p.overlap, side.branch, alone.force, alone.slope);
        own[i] = (1.0 - rigid) * own[i] + rigid * p.overlap;
      }
      const double blended = (1.0 - rigid) * e + rigid * e_alone;  // J/m
      if (p.cap_end != AxisPoint::kNoEnd) {
        // The point's energy w0 (sin^2 theta + c^2) ((1 - c^2) e_series + c^2 e_alone): its
        // derivatives in c and sin^2 theta (axis_quadrature.hpp, CapEndRate).
        const CapEndRate& end = q.cap_ends[p.cap_end];
        const double c = end.present ? end.c : 0.0;
        const double factor = p.weight > 0.0 && p.cap_base_weight > 0.0 ? p.weight / p.cap_base_weight : 0.0;
        sums.energy_per_cap_cos[p.cap_end] +=
            p.cap_base_weight * 2.0 * c * (blended + factor * (e_alone - e));
        sums.energy_per_sin2 += p.cap_base_weight * blended;
      }
      e = blended;
    }
    own[i] *= p.history_share;
    point_force[i] = f * p.weight;
    sums.force += point_force[i];
    sums.stiffness += k * p.weight;
    sums.energy += e * p.weight;
    sums.elastic_stiffness += k_elastic * p.weight;
    if (law_b != nullptr) sums.run_energy[p.run] += e * p.weight;
  }
  for (int r = 0; r < q.run_count; ++r) {
    const AxisRun& run = q.runs[r];
    const bool along_b = run.side == 1 && laws.b != nullptr;
    write_run_history(model, state, q, run, own, along_b ? *laws.b : *laws.a,
                      along_b ? laws.partner_of_b : laws.partner_of_a, history.candidates);
  }
  return sums;
}

/// Point laws (seed Eq. 1, 2): one force on the largest overlap, at the overlap-weighted
/// centroid of the contact.
template <class PointLaw>
NormalSums point_law_force(const PointLaw& law, const AxisQuadrature& q,
                           std::array<double, AxisQuadrature::kMaxPoints>& point_force) {
  // The largest overlap along the axis, not only at the quadrature nodes (those lie inside the
  // pieces, so a tilted or crossing contact would read less than its true delta).
  double deepest = q.deepest, weight_sum = 0.0;
  for (int i = 0; i < q.count; ++i) deepest = std::max(deepest, q.points[i].overlap);
  for (int i = 0; i < q.count; ++i) {
    // End-contact points are the line laws' (the point laws act on the deepest overlap alone).
    const double wgt = q.points[i].end_stiffness > 0.0
                           ? 0.0
                           : q.points[i].overlap * q.points[i].overlap * q.points[i].weight;
    point_force[i] = wgt;
    weight_sum += wgt;
  }
  NormalSums sums;
  sums.force = law.elastic_force(deepest);
  sums.stiffness = law.slope(deepest);
  sums.energy = law.stored_energy(deepest);
  sums.elastic_stiffness = sums.stiffness;  // the point laws are elastic
  for (int i = 0; i < q.count; ++i) {
    point_force[i] = weight_sum > 0.0 ? sums.force * point_force[i] / weight_sum : 0.0;
  }
  return sums;
}

/// The forces that make the cap blend a potential (axis_quadrature.hpp, CapEndRate): the
/// stored energy U depends on each end's c, on sin^2 theta = 1 - (u_a . u_b)^2 and on each
/// run's share 1 - c^2 rho, so the segments carry -dU/dq times the rate coefficients of each
/// such q, with d(sin^2 theta)/dt = -2 (u_a . u_b) (w_a - w_b) . (u_a x u_b) and, rho = d_E / D,
/// d(share)/dt = -2 c rho dc/dt - c^2 (dd_E/dt - rho dD/dt) / D. Their power goes into the
/// elastic power (the work the contact absorbs), so U changes only by the work done on it.
void add_cap_blend_forces(const AxisQuadrature& q, const NormalSums& sums, const Vec3& v_a,
                          const Vec3& w_a, const PartnerMotion& partner, ContactResult& out) {
  const Vec3& v_b = partner.velocity;
  const Vec3& w_b = partner.angular_velocity;
  double absorbed = 0.0;  // W
  // -g grad q on the pair; `own_a`: the rate's first segment is a.
  auto push = [&](const GeometryRate& r, double g, bool own_a) {
    if (g == 0.0) return;
    absorbed += g * (r.v_own.dot(own_a ? v_a : v_b) + r.w_own.dot(own_a ? w_a : w_b) +
                     r.v_other.dot(own_a ? v_b : v_a) + r.w_other.dot(own_a ? w_b : w_a));
    (own_a ? out.force_a : out.force_b) -= g * r.v_own;
    (own_a ? out.torque_a : out.torque_b) -= g * r.w_own;
    (own_a ? out.force_b : out.force_a) -= g * r.v_other;
    (own_a ? out.torque_b : out.torque_a) -= g * r.w_other;
  };
  for (int k = 0; k < 4; ++k) {
    const CapEndRate& r = q.cap_ends[k];
    if (r.present) push(r.cos_rate, sums.energy_per_cap_cos[k], r.owner_side == 0);
  }
  for (int i = 0; i < q.run_count; ++i) {
    const AxisRun& run = q.runs[i];
    if (run.share_end < 0 || run.share <= 0.0) continue;
    const CapEndRate& end = q.cap_ends[run.share_end];
    if (!end.present) continue;
    const double dU_dshare = sums.run_energy[i] / run.share;  // J: U_run is proportional to it
    const bool own_a = end.owner_side == 0;
    const double c = end.c, rho = run.share_rho;
    push(end.cos_rate, dU_dshare * (-2.0 * c * rho), own_a);
    if (!run.rho_capped && run.share_deepest > 0.0) {
      push(end.deep_rate, dU_dshare * (-c * c / run.share_deepest), own_a);
      push(run.deepest_rate, dU_dshare * (c * c * rho / run.share_deepest), own_a);
    }
  }
  if (sums.energy_per_sin2 != 0.0) {
    const Vec3 t_a = 2.0 * q.axis_cos * sums.energy_per_sin2 * q.axis_cross;  // N m
    out.torque_a += t_a;
    out.torque_b -= t_a;
    absorbed += sums.energy_per_sin2 * (-2.0 * q.axis_cos * (w_a - w_b).dot(q.axis_cross));
  }
  out.elastic_power += absorbed;
}

}  // namespace

ContactLaws stem_pair_laws(const Model& model, const ContactMatrix& matrix, int a, int b) {
  const int sa = model.segments.stem[a], sb = model.segments.stem[b];
  ContactLaws laws;
  laws.partner_of_a = model.stems[sb].material;
  laws.partner_of_b = model.stems[sa].material;
  laws.a = &matrix.law(sa, laws.partner_of_a);
  laws.b = &matrix.law(sb, laws.partner_of_b);
  return laws;
}

ContactLaws link_laws(const Model& model, const ContactMatrix& matrix, int a, int link) {
  ContactLaws laws;
  laws.partner_of_a = model.machine->link_partner[link];
  laws.a = &matrix.law(model.segments.stem[a], laws.partner_of_a);
  return laws;
}

void apply_history(const std::vector<HistoryCandidate>& history, State& state) {
  std::vector<std::uint8_t> reached(state.d_max.size());
  apply_history({&history}, state, 0, static_cast<int>(state.d_max.size()), reached);
}

void apply_history(const std::vector<const std::vector<HistoryCandidate>*>& lists, State& state,
                   int first_station, int last_station, std::vector<std::uint8_t>& reached) {
  std::fill(reached.begin() + first_station, reached.begin() + last_station, 0);
  for (const auto* list : lists)
    for (const HistoryCandidate& h : *list)
      if (!h.support && h.station >= first_station && h.station < last_station) reached[h.station] = 1;
  for (const auto* list : lists) {
    for (const HistoryCandidate& h : *list) {
      if (h.station < first_station || h.station >= last_station) continue;
      if (h.support && reached[h.station]) continue;
      double& d_max = state.d_max[h.station];
      std::int16_t& partner = state.d_max_partner[h.station];
      if (h.deformation > d_max || (h.deformation == d_max && h.deformation > 0.0 && h.partner < partner)) {
        d_max = h.deformation;
        partner = h.partner;
      }
      if (h.deformation > h.crack_deformation) state.damaged[h.station] = 1;
    }
  }
}

void evaluate_contact(const Model& model, const State& state, int a, const PartnerMotion& partner,
                      const ContactLaws& laws, const AxisQuadrature& q, double dt, Vec3* spring,
                      ContactResult& out, HistoryWrites& history) {
  out = ContactResult{};
  // The spring force the contact carried; dropped unless the friction below carries it on (a
  // contact that ends, or carries no normal force, loses its friction history).
  const Vec3 carried = spring != nullptr ? *spring : Vec3::Zero();
  if (spring != nullptr) *spring = Vec3::Zero();
  if (q.count == 0 || laws.a == nullptr || !laws.a->law) return;
  std::array<double, AxisQuadrature::kMaxPoints> point_force;  // N per point, [0, q.count) set by the law

  NormalSums sums;
  if (laws.a->is_line_law) {
    const auto& law_a = std::get<PlasticLaw>(*laws.a->law);
    const PlasticLaw* law_b = nullptr;
    if (laws.b != nullptr) {
      law_b = std::get_if<PlasticLaw>(laws.b->law.get());
      if (law_b == nullptr) law_b = &law_a;  // partner declared a point law: share a's curve
    }
    const bool want_elastic = laws.a->mu > 0.0 && spring != nullptr &&
                              laws.a->friction_model == FrictionSpec::Model::Spring;
    sums = line_law_forces(model, state, law_a, law_b, laws, q, point_force, history, want_elastic);
  } else {
    sums = std::visit(
        [&](const auto& law) -> NormalSums {
          using L = std::decay_t<decltype(law)>;
          if constexpr (std::is_same_v<L, PlasticLaw>) {
            return {};
          } else {
            return point_law_force(law, q, point_force);
          }
        },
        *laws.a->law);
  }

  if (sums.force == 0.0 && sums.stiffness == 0.0) {
    // No elastic force and no stiffness at any point (two crushed stems overlapping inside
    // their residual gaps, mostly): then the damping c = 2 zeta sqrt(k_t m) is zero, the
    // normal force is zero and so is the friction. The contact stays active (it overlaps),
    // with zero forces, as the full evaluation below would give.
    double weight = 0.0;
    Vec3 normal = Vec3::Zero();
    for (int i = 0; i < q.count; ++i) {
      weight += q.points[i].weight;
      normal += q.points[i].weight * q.points[i].normal;
    }
    out.elastic_energy = sums.energy;
    out.active = weight > 0.0 && normal.norm() > 1e-300;
    out.force_free = out.active;
    return;
  }

  const Vec3 centre_a = state.position[a];
  const Vec3 v_a = state.velocity[a], w_a = state.angular_velocity[a];
  auto velocity_a = [&](const Vec3& p) -> Vec3 { return v_a + w_a.cross(p - centre_a); };

  // Elastic point forces f_i (on a; -f_i on the partner), their moments and centroid.
  Vec3 force = Vec3::Zero(), moment_a = Vec3::Zero(), moment_b = Vec3::Zero();
  Vec3 centroid_a = Vec3::Zero(), centroid_b = Vec3::Zero(), normal = Vec3::Zero();
  double centroid_weight = 0.0;
  for (int i = 0; i < q.count; ++i) {
    const AxisPoint& p = q.points[i];
    const Vec3 f = point_force[i] * p.normal;  // N on a
    force += f;
    moment_a += (p.point_a - centre_a).cross(f);
    moment_b += (p.point_b - partner.reference).cross(f);
    const double wgt = sums.force > 0.0 ? point_force[i] : p.weight;
    centroid_a += wgt * p.point_a;
    centroid_b += wgt * p.point_b;
    normal += wgt * p.normal;
    centroid_weight += wgt;
  }
  out.force_a = force;
  out.torque_a = moment_a;
  out.force_b = -force;
  out.torque_b = -moment_b;
  // Work rate the elastic forces absorb: sum_i -f_i . (v_a(p_a,i) - v_b(p_b,i)) with
  // v(p) = v + w x r, and (w x r) . f = w . (r x f): -(v_a - v_b) . F - w_a . M_a + w_b . M_b.
  out.elastic_power = -(v_a - partner.velocity).dot(force) - w_a.dot(moment_a) +
                      partner.angular_velocity.dot(moment_b);
  out.elastic_energy = sums.energy;
  if ((q.any_cap_point || q.any_share) && laws.b != nullptr) add_cap_blend_forces(q, sums, v_a, w_a, partner, out);
  if (centroid_weight <= 0.0 || normal.norm() <= 1e-300) return;
  centroid_a /= centroid_weight;
  centroid_b /= centroid_weight;
  normal.normalize();
  out.active = true;
  out.stiffness = std::max(sums.stiffness, 0.0);
  // Only adaptive steps read the stiffness: fixed-step runs skip the per-point pass.
  if (model.adaptive_time_step && !q.constant_normal) {
    // Geometric stiffness: a point's normal runs from the partner's axis (or mesh feature) at
    // distance r to a's axis, so moving a sideways by u turns it by u / r and its force f sideways
    // by f u / r (crossed straws, curved parts, edges): f / r, N/m, across the normal.
    double geometric = 0.0;
    for (int i = 0; i < q.count; ++i) {
      const double r = (q.points[i].point_a - q.points[i].point_b).norm();
      if (point_force[i] > 0.0 && r > 0.0) geometric += point_force[i] / r;
    }
    out.stiffness += geometric;
  }

  // Normal damping c = 2 zeta sqrt(k_t m_eff) on the tangent stiffness; total never attractive.
  // A stem pair's ratio is the mean of both stems' laws (the same for either numbering).
  const double m_a = model.segments.mass[a];
  const double m_eff = partner.mass > 0.0 ? m_a * partner.mass / (m_a + partner.mass) : m_a;
  const double approach =
      -(velocity_a(centroid_a) - partner.point_velocity(centroid_b)).dot(normal);  // m/s
  const double zeta = laws.b != nullptr ? 0.5 * (laws.a->damping_ratio + laws.b->damping_ratio)
                                        : laws.a->damping_ratio;
  const double c = 2.0 * zeta * std::sqrt(std::max(sums.stiffness, 0.0) * m_eff);
  const double normal_total = std::max(0.0, sums.force + c * approach);  // N
  const double damping_force = normal_total - sums.force;
  if (damping_force != 0.0) {
    const Vec3 f = damping_force * normal;
    out.damping_force_a = f;
    out.damping_torque_a = (centroid_a - centre_a).cross(f);
    out.damping_torque_b = (centroid_b - partner.reference).cross(-f);
    out.force_a += f;
    out.torque_a += out.damping_torque_a;
    out.force_b -= f;
    out.torque_b += out.damping_torque_b;
    out.damping_power += damping_force * approach;
  }

  // Friction at the contact point on a's surface (the material pair's, physics.md §3).
  const PairLaw& pair = *laws.a;
  if (pair.mu > 0.0 && normal_total > 0.0) {
    const Vec3 contact = centroid_a - model.segments.radius[a] * normal;
    const Vec3 v_rel = velocity_a(contact) - partner.point_velocity(contact);
    const Vec3 v_t = tangential_velocity(v_rel, normal);
    Vec3 force = Vec3::Zero();
    if (pair.friction_model == FrictionSpec::Model::Spring && spring != nullptr) {
      // Cundall–Strack: k_t = ratio * k_n on the contact's elastic normal stiffness (the
      // slope it would unload with: a yielding contact's tangent is up to 450 times softer and
      // would let the spring give way over millimetres), damped like the normal direction.
      const double k_t = pair.stiffness_ratio * std::max(sums.elastic_stiffness, 0.0);
      out.stiffness = std::max(out.stiffness, k_t);
      const double c_t = 2.0 * zeta * std::sqrt(k_t * m_eff);
      *spring = carried;
      const SpringFriction fr =
          spring_friction(*spring, normal, v_t, dt, k_t, c_t, normal_total, pair.mu);
      force = fr.force;
      out.friction_power += fr.work_rate;
      out.tangential_energy = fr.stored_energy;
    } else {
      // Werner–Haff; automatic viscosity: the stiffest that stays stable explicitly,
      // 0.1 m_eff / dt, on the step being taken (adaptive steps vary).
      const double step = state.time_step > 0.0 ? state.time_step
                                                : (model.time_step > 0.0 ? model.time_step : 1e-6);
      const double gamma = pair.gamma_t > 0.0 ? pair.gamma_t : 0.1 * m_eff / step;
      const FrictionForce fr = werner_haff_friction(v_t, normal_total, pair.mu, gamma);
      force = fr.force;
      out.friction_power += fr.dissipated_power;
    }
    out.friction_force_a = force;
    out.friction_torque_a = (contact - centre_a).cross(force);
    out.friction_torque_b = (contact - partner.reference).cross(-force);
    out.force_a += force;
    out.torque_a += out.friction_torque_a;
    out.force_b -= force;
    out.torque_b += out.friction_torque_b;
  }
}

}  // namespace stemsim
