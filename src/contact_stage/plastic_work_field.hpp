#pragma once
// The plastic work of the contacts (physics.md §5, issue 10 item 5), computed from the laws'
// curves, not from the contact forces: a location of a stem loaded past its history d_max to
// d_new by a contact has dissipated W(d_new) - W(d_max) more per unit length, where
// W(d) = E_v(d) - E_branch(d) is the area between the virgin curve and the unloading branch
// from d, plus, where the location cracks, the energy the force drop releases,
// E_v,intact(d_crack) - E_v,damaged(d_crack). Every contact that loads the location counts
// (a straw between two plates is crushed from both sides: two contacts, twice the work).
// Summed at the history nodes, each standing for its node spacing of axis. A law whose forces
// disagree with its own curves leaves the energy balance open.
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
  /// are applied (call before apply_history). Stations are summed in index order, so the
  /// total does not depend on which thread found which candidate.
  void add_step(const Model& model, const ContactMatrix& matrix, const State& state,
                const std::vector<const std::vector<HistoryCandidate>*>& candidates);
  double total() const { return total_; }  // J

 private:
  // Per station, this step: contacts pressing it, the deepest candidate, whether it cracks.
  std::vector<int> contacts_;
  std::vector<double> deepest_;
  std::vector<std::int16_t> partner_;
  std::vector<char> cracks_;
  std::vector<std::uint64_t> touched_;  // bit per station
  double total_ = 0.0;
};

/// W(d_max) per unit length (J/m) of a location of stem `stem` with that history under the law
/// of `partner` (see the file comment); 0 for laws without plastic history and d_max <= 0.
double location_plastic_work(const PairLaw& law, double d_max, bool damaged, bool starts_damaged);

}  // namespace stemsim
