#pragma once
// The plastic work of the contacts (physics.md §5, issue 10 item 5), computed from the laws'
// curves, not from the contact forces. A contact with deformation d at a stem location whose
// history rises from D0 to D1 this step dissipates, per unit length,
//   [W(max(d, D0)) - W(D0)] + [e(d; max(d, D0)) - e(d; D1)],
// W(D) = E_v(D) - e(D; D) the area between the virgin curve and the unloading branch from D
// (plus the force drop's energy where the location cracks), e(d; D) the energy the branch of D
// stores at d. The first term is the loading past D0 on the virgin curve, the second the
// energy a contact under the history loses when another contact raises it (a straw between
// two plates: the contact carrying the weight sets d_max, the other sits just under it on the
// branch). Summed over every contact pressing the location, at the history nodes, each
// standing for its node spacing of axis. A law whose forces disagreed with its own curves
// would leave the energy balance open.
#include <cstdint>
#include <vector>

#include "contact_stage/contact_evaluation.hpp"
#include "contact_stage/contact_matrix.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

class PlasticWorkLedger {
 public:
  /// Adds the work of this step's history candidates, read against the history before they
  /// are applied (call before apply_history). The terms are summed in a sorted order, so the
  /// total does not depend on which thread found which candidate.
  void add_step(const Model& model, const ContactMatrix& matrix, const State& state,
                const std::vector<const std::vector<HistoryCandidate>*>& candidates);
  double total() const { return total_; }  // J
  /// Continues from a total saved in a checkpoint (between steps the ledger holds only a
  /// cache of values it can compute again).
  void restore_total(double total) { total_ = total; }

 private:
  struct Term {
    int station;
    double deformation;
    std::int16_t partner;
    double work;  // J
  };
  // Per station, this step: the deepest candidate (the new d_max) and whether it cracks.
  std::vector<double> deepest_;
  std::vector<std::int16_t> partner_;
  std::vector<char> cracks_;
  std::vector<Term> terms_;
  double total_ = 0.0;
  // Per station: W of the last (d_max, damaged, partner) it was evaluated at. A location
  // loaded step after step reads W at its old d_max, which the step before evaluated as its
  // new one. A cache only: a miss computes the same value.
  struct KnownWork {
    double d_max = -1.0;
    std::int16_t partner = -1;
    bool damaged = false;
    double work = 0.0;  // J/m
  };
  std::vector<KnownWork> known_;
  double work_at(const PairLaw& law, int station, double d_max, std::int16_t partner, bool damaged,
                 bool starts_damaged);
};

/// W(D) per unit length (J/m) of a location of a stem with history D under `law` (see the
/// file comment); 0 for laws without plastic history and D <= 0.
double location_plastic_work(const PairLaw& law, double d_max, bool damaged, bool starts_damaged);

}  // namespace stemsim
