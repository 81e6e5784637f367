#pragma once
// The plastic work of the contacts (physics.md §5, issue 10 item 5), computed from the laws'
// curves, not from the contact forces, at the quadrature points the forces act at.
//
// A point's side stores U(d; D) per unit length under the history D it reads:
//   U(d; D) = e(d; D)             for d <= D (the unloading/reloading branch of D),
//   U(d; D) = E_v(d) - W(D)       for d >  D (on the virgin curve past D),
// with E_v the virgin curve's energy, e(d; D) what the branch of D stores at d and
// W(D) = E_v(D) - e(D; D) the area between the virgin curve and the branch (plus the force
// drop's energy where the location cracks). At a fixed history the point's force is dU/dd, so
// the forces' work on it is the change of U; what the history's raise from D0 to D1 (the
// interpolated d_max before and after the step's candidates) takes out of U at the step's
// deformation d is dissipated:
//   w = U(d; D0) - U(d; D1),
// which is W(D1) - W(D0) for D1 < d (the interpolant short of the point: the rest of the
// loading is booked when the history reaches it). U, W and e take the curve set (intact or
// damaged) of the history they are read under. Summed over the points' sides, each standing
// for its share of axis. A law whose forces disagreed with its own curves would leave the
// energy balance open.
#include <vector>

#include "contact_stage/contact_evaluation.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

class PlasticWorkLedger {
 public:
  /// Adds the work of this step's point sides, read against the history after the step's
  /// candidates raised it (call after apply_history). `lists`: one per thread of the step,
  /// each holding whole power blocks in contact order, `blocks` of them in all; the total is
  /// summed per block, then over blocks in order, so it does not depend on the thread count.
  void add_points(const Model& model, const State& state,
                  const std::vector<const std::vector<PlasticPoint>*>& lists, std::size_t blocks);
  double total() const { return total_; }  // J
  /// Continues from a total saved in a checkpoint (between steps the ledger holds nothing
  /// else).
  void restore_total(double total) { total_ = total; }

 private:
  std::vector<double> block_work_;  // J, this step per power block
  double total_ = 0.0;
};

/// W(D) per unit length (J/m) of a location with history D under `law` (see the file
/// comment); 0 for D <= 0.
double location_plastic_work(const PlasticLaw& law, double d_max, bool damaged, bool starts_damaged);
/// w of the file comment, J/m: what the raise of a point's history from (d0, damaged0) to
/// (d1, damaged1) dissipates at deformation d.
double point_plastic_work(const PlasticLaw& law, double d, double d0, bool damaged0, double d1,
                          bool damaged1, bool starts_damaged);

}  // namespace stemsim
