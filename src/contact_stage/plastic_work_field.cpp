#include "contact_stage/plastic_work_field.hpp"

#include <algorithm>
#include <cmath>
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

void PlasticWorkLedger::add_step(const Model& model, const ContactMatrix& matrix, const State& state,
                                 const std::vector<const std::vector<HistoryCandidate>*>& candidates) {
  const std::size_t stations = state.d_max.size();
  if (contacts_.size() != stations) {
    contacts_.assign(stations, 0);
    deepest_.assign(stations, 0.0);
    partner_.assign(stations, -1);
    cracks_.assign(stations, 0);
    touched_.assign((stations + 63) / 64, 0);
  }
  bool any = false;
  for (const auto* list : candidates) {
    for (const HistoryCandidate& h : *list) {
      if (h.support || !(h.deformation > 0.0)) continue;
      const auto st = static_cast<std::size_t>(h.station);
      ++contacts_[st];
      touched_[st / 64] |= std::uint64_t{1} << (st % 64);
      any = true;
      // The deepest candidate (ties: the lower partner, as apply_history) sets the new d_max.
      if (h.deformation > deepest_[st] || (h.deformation == deepest_[st] && h.partner < partner_[st])) {
        deepest_[st] = h.deformation;
        partner_[st] = h.partner;
      }
      if (h.deformation > h.crack_deformation) cracks_[st] = 1;
    }
  }
  if (!any) return;
  const int k = model.stations_per_segment;
  double step = 0.0;
  for (std::size_t word = 0; word < touched_.size(); ++word) {
    for (std::uint64_t bits = touched_[word]; bits != 0; bits &= bits - 1) {
      const std::size_t st = word * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
      const double before = std::max(state.d_max[st], 0.0);
      if (deepest_[st] > before && partner_[st] >= 0) {
        const int segment = static_cast<int>(st) / k;
        const int stem = model.segments.stem[segment];
        const bool starts_damaged = model.stems[stem].starts_damaged;
        const bool was_damaged = state.damaged[st] != 0;
        const int old_partner = state.d_max_partner[st] >= 0 ? state.d_max_partner[st] : partner_[st];
        const double spacing = 2.0 * model.segments.half_length[segment] / k;  // m per node
        const double w_new = location_plastic_work(matrix.law(stem, partner_[st]), deepest_[st],
                                                   was_damaged || cracks_[st], starts_damaged);
        const double w_old = location_plastic_work(matrix.law(stem, old_partner), before, was_damaged,
                                                   starts_damaged);
        step += contacts_[st] * spacing * (w_new - w_old);
      }
      contacts_[st] = 0;
      deepest_[st] = 0.0;
      partner_[st] = -1;
      cracks_[st] = 0;
    }
    touched_[word] = 0;
  }
  total_ += step;
}

}  // namespace stemsim
