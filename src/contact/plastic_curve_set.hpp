#pragma once
// One parameter set of the plastic contact law (physics.md §2): the virgin curve plus the
// residual deformation d_p = g(d_max) and the unloading/reloading branch
//   f_u(d) = f_v(d_max) ((d - d_p) / (d_max - d_p))^n_u,  0 for d <= d_p.
// All per contact: d, d_max, d_p in m, forces in N/m, energies in J/m.
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "contact/piecewise_cubic.hpp"
#include "contact/virgin_curve.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

class PlasticCurveSet {
 public:
  /// Validates `plasticity` (InputError at plasticity.source, or at `fallback` when that has
  /// no file, keys "<where>.elastic_limit", ".lambda_p", ".unload_exponent", ".table_d_max",
  /// ".table_d_p"): elastic_limit >= 0, lambda_p in [0, 1), unload_exponent > 0, table of equal
  /// lengths >= 2, d_max strictly increasing >= 0, d_p non-decreasing with 0 <= d_p < d_max
  /// (d_p = 0 where d_max = 0).
  PlasticCurveSet(VirginCurve virgin, const PlasticitySpec& plasticity,
                  const SourceRef& fallback = {});

  /// Makes the parametric rule dissipative on (0, d_limit] (d_limit: the largest deformation
  /// a contact can reach, e.g. the stem's diameter): where d_p = lambda_p (d_max - d_y) would
  /// let the unloading branch store more than the loading put in, so that the plastic work
  /// W(d_max) = E_v(d_max) - S(d_max) (S: the branch's stored energy at d_max) would fall as
  /// d_max grows (the virgin curve stiffening past d_touch), d_p is raised to the smallest value
  /// that keeps W(d_max) = max over d <= d_max of W_rule(d): continuous in d_max, W >= 0 and
  /// never decreasing. No effect with a measured d_p table (that is warned about instead).
  void keep_dissipative(double d_limit);

  /// Residual deformation d_p(d_max), m. Parametric: 0 for d_max <= d_y, then
  /// lambda_p (d_max - d_y), raised where keep_dissipative() says so. Table: monotone PCHIP through (d_max_i, d_p_i); below the first
  /// point 0 up to the elastic limit, then a straight line to the first point; past the last
  /// point linear with the end slope clamped to [0, 1] (so d_p < d_max stays true). Always
  /// clamped to [0, d_max].
  double residual(double d_max) const;

  /// Force per length at deformation d (m) with history d_max (m): the virgin curve for
  /// d >= d_max, else the unloading branch; the virgin curve while d_max has not passed the
  /// elastic limit (physics.md §3: below it the contact is elastic, whatever n_u) or
  /// d_max - d_p is tiny.
  double force(double d, double d_max) const {
    if (d >= d_max) return virgin_.force(d);
    const double d_p = residual(d_max), gap = d_max - d_p;
    if (elastic(d_max, gap)) return virgin_.force(d);
    if (d <= d_p) return 0.0;
    return virgin_.force(d_max) * power((d - d_p) / gap);
  }
  /// sup{d >= 0 : force(d, d_max) = 0}, m: d_p on an unloading branch, else where the virgin
  /// curve starts to rise; -1 if the force at d = 0 is already positive.
  double zero_force_limit(double d_max) const { return zero_force_limit(branch(d_max)); }
  /// force(d, d_max), slope(d, d_max) and stored_energy(d, d_max) in one evaluation.
  struct State {
    double force = 0.0;   // N/m
    double slope = 0.0;   // N/m^2
    double energy = 0.0;  // J/m, recoverable
  };
  State evaluate(double d, double d_max) const;

  /// The unloading branch under one history d_max, with the virgin force there looked up
  /// once: evaluate(d, branch(d_max)) == evaluate(d, d_max), cheaper when d_max is fixed and d
  /// varies (the series split's Newton iterations).
  struct Branch {
    double d_max = 0.0;  // m
    double d_p = 0.0;    // m, residual(d_max)
    double gap = 0.0;    // m, d_max - d_p; 0 while the history is elastic (virgin curve)
    double f_max = 0.0;  // N/m, f_v(d_max) on an unloading branch (0 while gap is 0)
    /// True if d in (d_p, d_max] follows f_u (else the virgin curve holds there).
    bool unloading() const { return gap > kTinyGap && f_max > 0.0; }
  };
  /// Inline: every quadrature point looks its branch up (a call returning the struct through
  /// memory stalled the loads that read it right after).
  Branch branch(double d_max) const {
    Branch b;
    b.d_max = d_max;
    b.d_p = residual(d_max);
    b.gap = d_max - b.d_p;
    if (elastic(d_max, b.gap)) {
      b.gap = 0.0;  // the virgin curve below d_max too: f_max is not read (evaluate, unloading())
      return b;
    }
    b.f_max = virgin_.force(d_max);
    return b;
  }
  State evaluate(double d, const Branch& branch) const;
  /// The elastic stiffness of the state at d under `branch` (N/m^2): the slope of the branch
  /// the location would unload along from here. On an unloading or reloading branch and below
  /// the elastic limit it is the tangent; on the virgin curve past the elastic limit (d at or
  /// above d_max) it is the unloading slope at the top of the branch from d,
  /// n_u f_v(d) / (d - d_p(d)), not the yielding tangent (which may be hundreds of times
  /// softer). The contact's friction spring takes its stiffness from it (physics.md §3).
  /// `force` and `slope`: the state evaluate(d, branch) gave (only a point on the virgin
  /// curve past the elastic limit differs from its tangent).
  double elastic_slope(double d, const Branch& branch, double force, double slope) const {
    if (d < branch.d_max || d <= elastic_limit_) return slope;
    const double gap = d - residual(d);
    return gap <= kTinyGap ? slope : n_u_ * force / gap;
  }
  /// zero_force_limit(branch.d_max).
  double zero_force_limit(const Branch& branch) const {
    return branch.unloading() ? branch.d_p : virgin_.zero_force_end();
  }
  /// f_max^(1 / n_u) / gap (N/m)^(1/n_u) / m: on the branch f_u(d)^(1/n_u) = this (d - d_p),
  /// linear in d, which makes the series split of two branches with one n_u closed-form.
  double branch_root_slope(const Branch& branch) const;
  /// Tangent stiffness df/dd, N/m^2 (0 for d <= d_p).
  double slope(double d, double d_max) const;
  /// Recoverable energy per length at d (J/m): integral of f_u from d_p to d. For d >= d_max
  /// the state is on the virgin curve and d_max = d is used.
  double stored_energy(double d, double d_max) const;
  /// Energy per length dissipated by loading to d_max and unloading fully, J/m:
  /// energy(d_max) - stored_energy(d_max, d_max). Negative only if the unloading branch lies
  /// above the virgin curve (n_u < 1, or a convex virgin curve below d_y).
  double plastic_work(double d_max) const {
    return virgin_.energy(d_max) - stored_energy(d_max, d_max);
  }
  /// Thermodynamic check: the smallest d_max in (0, d_limit] (scanned on 2000 points) where
  /// plastic_work(d_max) is negative or decreases as d_max grows, i.e. where the unloading
  /// branch would return more energy than loading put in. +infinity if none. Happens when
  /// f_v rises steeply (densification past d_touch): the branch from f_v(d_max) down to d_p then
  /// lies far above the virgin curve. The solver may warn about it at load time.
  double energy_release_onset(double d_limit) const;
  /// Largest tangent stiffness over all states with d, d_max <= d_limit (N/m^2): the virgin
  /// slope and the unloading slope at d_max, n_u f_v(d_max) / (d_max - d_p) (for n_u < 1 the
  /// branch is unbounded at d_p; the secant f_v(d_max) / (d_max - d_p) is used instead).
  /// Scans the d_max range on 200 points plus the curve's knots.
  double max_slope(double d_limit) const;

  const VirginCurve& virgin() const { return virgin_; }
  double elastic_limit() const { return elastic_limit_; }  // m, d_y
  double lambda_p() const { return lambda_p_; }
  double unload_exponent() const { return n_u_; }
  bool has_residual_table() const { return residual_table_.has_value(); }

  static constexpr double kTinyGap = 1e-15;  // m: d_max - d_p below this = not yet loaded
  /// The history d_max leaves the contact elastic: unloading and reloading follow the virgin
  /// curve (d_max at most the elastic limit, or no gap to unload across).
  bool elastic(double d_max, double gap) const {
    return gap <= kTinyGap || d_max <= elastic_limit_;
  }

 private:
  double power(double ratio) const {  // ratio^n_u, ratio in (0, 1]
    if (n_u_ == 1.0) return ratio;
    if (n_u_ == 2.0) return ratio * ratio;
    return std::pow(ratio, n_u_);
  }
  double power_minus_one(double ratio) const {  // ratio^(n_u - 1), ratio in (0, 1]
    if (n_u_ == 1.0) return 1.0;
    if (n_u_ == 2.0) return ratio;
    return std::pow(ratio, n_u_ - 1.0);
  }

  VirginCurve virgin_;
  double elastic_limit_ = 0.0;                    // m, d_y
  double lambda_p_ = 0.0;                         // d_p / (d_max - d_y)
  double n_u_ = 1.0;                              // unloading exponent
  std::optional<PiecewiseCubic> residual_table_;  // d_p(d_max) when measured
  // keep_dissipative(): running maximum of the rule's plastic work at d_max = i * floor_step_
  // (J/m), used past floor_onset_ (m, the first sample where it decreases; +inf if none).
  std::vector<double> work_floor_;
  double floor_step_ = 0.0;
  double floor_onset_ = std::numeric_limits<double>::infinity();
  double rule_residual(double d_max) const;
  double table_end_slope_ = 0.0;                  // past the last table point, in [0, 1]
};

}  // namespace stemsim
