#include "contact_stage/plastic_work_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <variant>

namespace stemsim {

double location_plastic_work(const PairLaw& law, double d_max, bool damaged, bool starts_damaged) {
  if (!(d_max > 0.0) || !law.law) return 0.0;
  const auto* plastic = std::get_if<PlasticLaw>(law.law.get());
  if (plastic == nullptr) return 0.0;
  double w = plastic->curves(damaged).plastic_work(d_max);
  if (damaged && !starts_damaged && plastic->has_own_damaged_set()) {
    // Loaded on the intact curve up to d_crack, then on the damaged one: the force drop at
    // d_crack released the difference of the two virgin energies there.
    const double d_crack = plastic->crack_deformation();
    w += plastic->curves(false).virgin().energy(d_crack) - plastic->curves(true).virgin().energy(d_crack);
  }
  return w;
}

namespace {

/// e(d; D) per unit length (J/m): what the branch of history D stores at deformation d.
double branch_energy(const PairLaw& law, double d, double d_max, bool damaged) {
  const auto* plastic = law.law ? std::get_if<PlasticLaw>(law.law.get()) : nullptr;
  if (plastic == nullptr || !(d > 0.0)) return 0.0;
  return plastic->curves(damaged).stored_energy(d, std::max(d_max, 0.0));
}

}  // namespace

double PlasticWorkLedger::work_at(const PairLaw& law, int station, double d_max, std::int16_t partner,
                                  bool damaged, bool starts_damaged) {
  KnownWork& known = known_[static_cast<std::size_t>(station)];
  if (known.d_max == d_max && known.partner == partner && known.damaged == damaged) return known.work;
  known = {d_max, partner, damaged, location_plastic_work(law, d_max, damaged, starts_damaged)};
  return known.work;
}

void PlasticWorkLedger::add_step(const Model& model, const ContactMatrix& matrix, const State& state,
                                 const std::vector<const std::vector<HistoryCandidate>*>& candidates) {
  const std::size_t stations = state.d_max.size();
  if (deepest_.size() != stations) {
    deepest_.assign(stations, 0.0);
    partner_.assign(stations, -1);
    cracks_.assign(stations, 0);
    known_.assign(stations, KnownWork{});
  }
  // The new d_max of every station (ties: the lower partner, as apply_history).
  for (const auto* list : candidates) {
    for (const HistoryCandidate& h : *list) {
      if (h.support || !(h.deformation > 0.0)) continue;
      const auto st = static_cast<std::size_t>(h.station);
      if (h.deformation > deepest_[st] || (h.deformation == deepest_[st] && h.partner < partner_[st])) {
        deepest_[st] = h.deformation;
        partner_[st] = h.partner;
      }
      if (h.deformation > h.crack_deformation) cracks_[st] = 1;
    }
  }
  const int k = model.stations_per_segment;
  terms_.clear();
  for (const auto* list : candidates) {
    for (const HistoryCandidate& h : *list) {
      if (h.support || !(h.deformation > 0.0) || h.partner < 0) continue;
      const auto st = static_cast<std::size_t>(h.station);
      const double d0 = std::max(state.d_max[st], 0.0), d1 = deepest_[st];
      if (!(d1 > d0)) continue;  // the history does not move: nothing is booked
      const int segment = h.station / k;
      const int stem = model.segments.stem[segment];
      const bool starts_damaged = model.stems[stem].starts_damaged;
      const bool before = state.damaged[st] != 0, after = before || cracks_[st];
      const PairLaw& law = matrix.law(stem, h.partner);
      const double d = h.deformation, top = std::max(d, d0);
      const bool top_damaged = d > d0 ? after : before;
      const double loading = work_at(law, h.station, top, h.partner, top_damaged, starts_damaged) -
                             work_at(law, h.station, d0, h.partner, before, starts_damaged);
      // The contact that sets the new d_max (d = D1 > D0) loses nothing to the raise: both
      // branch energies are e(d; d), the same value.
      const double raised = d == d1 && d > d0 ? 0.0
                                              : branch_energy(law, d, top, top_damaged) -
                                                    branch_energy(law, d, d1, after);
      const double spacing = 2.0 * model.segments.half_length[segment] / k;  // m per node
      terms_.push_back({h.station, d, h.partner, spacing * (loading + raised)});
    }
  }
  for (const auto* list : candidates)
    for (const HistoryCandidate& h : *list) {
      deepest_[static_cast<std::size_t>(h.station)] = 0.0;
      partner_[static_cast<std::size_t>(h.station)] = -1;
      cracks_[static_cast<std::size_t>(h.station)] = 0;
    }
  if (terms_.empty()) return;
  std::sort(terms_.begin(), terms_.end(), [](const Term& x, const Term& y) {
    return std::tie(x.station, x.deformation, x.partner, x.work) <
           std::tie(y.station, y.deformation, y.partner, y.work);
  });
  double step = 0.0;
  for (const Term& t : terms_) step += t.work;
  total_ += step;
}

}  // namespace stemsim
