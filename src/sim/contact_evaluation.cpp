#include "sim/contact_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "contact/friction.hpp"
#include "contact/series_split.hpp"
#include "sim/machine_model.hpp"

namespace stemsim {

namespace {

/// This contact's history candidates are history[first, end): one per station, its largest.
struct HistorySink {
  std::vector<HistoryCandidate>& history;
  std::size_t first;
  void add(int station, double d, const PairLaw& law, int partner) {
    for (std::size_t i = first; i < history.size(); ++i) {
      HistoryCandidate& h = history[i];
      if (h.station == station) {
        if (d > h.deformation) {
          h.deformation = d;
          h.crack_deformation = law.crack_deformation;
          h.partner = static_cast<std::int16_t>(partner);
        }
        return;
      }
    }
    history.push_back({station, d, law.crack_deformation, static_cast<std::int16_t>(partner)});
  }
};

/// One side's history candidate for the station its points are on now: consecutive points of
/// a station (its Gauss points) fold into one running maximum before reaching the sink.
struct PendingHistory {
  HistorySink& sink;
  const PairLaw& law;
  int partner;
  int station = -1;
  double deformation = 0.0;  // m
  void add(int s, double d) {
    if (s == station) {
      deformation = std::max(deformation, d);
      return;
    }
    flush();
    station = s;
    deformation = d;
  }
  void flush() {
    if (station >= 0) sink.add(station, deformation, law, partner);
    station = -1;
  }
};

/// Elastic normal force (N) at each quadrature point; returns the tangent stiffness (N/m).
struct NormalSums {
  double force = 0.0;      // N, sum of the point forces
  double stiffness = 0.0;  // N/m
  double energy = 0.0;     // J
};

/// The branch of one side's curve under the history of its station, looked up again only when
/// the station changes (a station's Gauss points come in a row).
struct StationBranch {
  int station = -1;
  const PlasticCurveSet* curves = nullptr;
  PlasticCurveSet::Branch branch;
  double zero_limit = 0.0;  // m, curves->zero_force_limit(branch)
  void at(const State& state, const PlasticLaw& law, int s) {
    if (s == station) return;
    station = s;
    curves = &law.curves(state.damaged[s] != 0);
    branch = curves->branch(state.d_max[s]);
    zero_limit = curves->zero_force_limit(branch);
  }
};

NormalSums line_law_forces(const State& state, const PlasticLaw& law_a, const PlasticLaw* law_b,
                           const ContactLaws& laws, const AxisQuadrature& q,
                           std::array<double, AxisQuadrature::kMaxPoints>& point_force,
                           HistorySink& history) {
  NormalSums sums;
  StationBranch side_a, side_b;
  PendingHistory history_a{history, *laws.a, laws.partner_of_a};
  PendingHistory history_b{history, laws.b != nullptr ? *laws.b : *laws.a, laws.partner_of_b};
  for (int i = 0; i < q.count; ++i) {
    const AxisPoint& p = q.points[i];
    side_a.at(state, law_a, p.station_a);
    double f = 0.0, k = 0.0, e = 0.0;  // N/m, N/m^2, J/m
    if (law_b == nullptr) {
      // Plate / mesh: the stem takes the whole deformation.
      const PlasticCurveSet::State s = side_a.curves->evaluate(p.overlap, side_a.branch);
      f = s.force;
      k = s.slope;
      e = s.energy;
      history_a.add(p.station_a, p.overlap);
    } else {
      // Stem pair: the overlap is shared in series, f_a(d_a) = f_b(d_b), d_a + d_b = delta;
      // the series stiffness k_a k_b / (k_a + k_b).
      side_b.at(state, *law_b, p.station_b);
      double d_a = 0.0;
      if (split_in_zero_interval(side_a.zero_limit, side_b.zero_limit, p.overlap, d_a)) {
        // Both stems unloaded below where their forces start (crushed stems, mostly): no
        // force; the history still sees the parts where they could change it (a table may
        // start with zeros past d_max; a part below d_max and its crack deformation changes
        // nothing in apply_history).
        const double d_b = p.overlap - d_a;
        if (d_a >= side_a.branch.d_max || d_a > history_a.law.crack_deformation)
          history_a.add(p.station_a, d_a);
        if (d_b >= side_b.branch.d_max || d_b > history_b.law.crack_deformation)
          history_b.add(p.station_b, d_b);
        point_force[i] = 0.0;
        continue;
      }
      const SeriesSplit split =
          split_overlap(*side_a.curves, side_a.branch, *side_b.curves, side_b.branch, p.overlap);
      f = split.force;
      const double ka = split.state1.slope, kb = split.state2.slope;
      k = (ka > 0.0 && kb > 0.0) ? ka * kb / (ka + kb) : 0.0;
      e = split.state1.energy + split.state2.energy;
      history_a.add(p.station_a, split.d1);
      history_b.add(p.station_b, split.d2);
    }
    point_force[i] = f * p.weight;
    sums.force += point_force[i];
    sums.stiffness += k * p.weight;
    sums.energy += e * p.weight;
  }
  history_a.flush();
  history_b.flush();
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
    const double wgt = q.points[i].overlap * q.points[i].overlap * q.points[i].weight;
    point_force[i] = wgt;
    weight_sum += wgt;
  }
  NormalSums sums;
  sums.force = law.elastic_force(deepest);
  sums.stiffness = law.slope(deepest);
  sums.energy = law.stored_energy(deepest);
  for (int i = 0; i < q.count; ++i) {
    point_force[i] = weight_sum > 0.0 ? sums.force * point_force[i] / weight_sum : 0.0;
  }
  return sums;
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
  apply_history(history, state, 0, static_cast<int>(state.d_max.size()));
}

void apply_history(const std::vector<HistoryCandidate>& history, State& state, int first_station,
                   int last_station) {
  for (const HistoryCandidate& h : history) {
    if (h.station < first_station || h.station >= last_station) continue;
    double& d_max = state.d_max[h.station];
    std::int16_t& partner = state.d_max_partner[h.station];
    if (h.deformation > d_max || (h.deformation == d_max && h.deformation > 0.0 && h.partner < partner)) {
      d_max = h.deformation;
      partner = h.partner;
    }
    if (h.deformation > h.crack_deformation) state.damaged[h.station] = 1;
  }
}

void evaluate_contact(const Model& model, const State& state, int a, const PartnerMotion& partner,
                      const ContactLaws& laws, const AxisQuadrature& q, double dt,
                      ContactResult& out, std::vector<HistoryCandidate>& history) {
  out = ContactResult{};
  if (q.count == 0 || laws.a == nullptr || !laws.a->law) return;
  HistorySink sink{history, history.size()};
  std::array<double, AxisQuadrature::kMaxPoints> point_force;  // N per point, [0, q.count) set by the law

  NormalSums sums;
  if (laws.a->is_line_law) {
    const auto& law_a = std::get<PlasticLaw>(*laws.a->law);
    const PlasticLaw* law_b = nullptr;
    if (laws.b != nullptr) {
      law_b = std::get_if<PlasticLaw>(laws.b->law.get());
      if (law_b == nullptr) law_b = &law_a;  // partner declared a point law: share a's curve
    }
    sums = line_law_forces(state, law_a, law_b, laws, q, point_force, sink);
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
  if (centroid_weight <= 0.0 || normal.norm() <= 1e-300) return;
  centroid_a /= centroid_weight;
  centroid_b /= centroid_weight;
  normal.normalize();
  out.active = true;

  // Normal damping c = 2 zeta sqrt(k_t m_eff) on the tangent stiffness; total never attractive.
  const double m_a = model.segments.mass[a];
  const double m_eff = partner.mass > 0.0 ? m_a * partner.mass / (m_a + partner.mass) : m_a;
  const double approach =
      -(velocity_a(centroid_a) - partner.point_velocity(centroid_b)).dot(normal);  // m/s
  const double c = 2.0 * laws.a->damping_ratio * std::sqrt(std::max(sums.stiffness, 0.0) * m_eff);
  const double normal_total = std::max(0.0, sums.force + c * approach);  // N
  const double damping_force = normal_total - sums.force;
  if (damping_force != 0.0) {
    const Vec3 f = damping_force * normal;
    out.force_a += f;
    out.torque_a += (centroid_a - centre_a).cross(f);
    out.force_b -= f;
    out.torque_b += (centroid_b - partner.reference).cross(-f);
    out.damping_power += damping_force * approach;
  }

  // Werner–Haff friction at the contact point on a's surface.
  if (laws.a->mu > 0.0 && normal_total > 0.0) {
    const Vec3 contact = centroid_a - model.segments.radius[a] * normal;
    const Vec3 v_rel = velocity_a(contact) - partner.point_velocity(contact);
    const Vec3 v_t = tangential_velocity(v_rel, normal);
    // Automatic viscosity: the stiffest that stays stable explicitly, 0.1 m_eff / dt.
    const double gamma = laws.a->gamma_t > 0.0 ? laws.a->gamma_t : 0.1 * m_eff / dt;
    const FrictionForce fr = werner_haff_friction(v_t, normal_total, laws.a->mu, gamma);
    out.force_a += fr.force;
    out.torque_a += (contact - centre_a).cross(fr.force);
    out.force_b -= fr.force;
    out.torque_b += (contact - partner.reference).cross(-fr.force);
    out.friction_power += fr.dissipated_power;
  }
}

}  // namespace stemsim
