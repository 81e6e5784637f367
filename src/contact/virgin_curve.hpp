#pragma once
// The virgin loading curve f_v(d) of a stem contact (physics.md §2): force per unit contact
// length (N/m) as a function of the radial deformation d (m) of the cross-section at that
// contact. Monotone non-decreasing, C1 except at the first table point (see from_table).
// Stored as a piecewise cubic, so force, slope and the exact energy integral cost one binary
// search and a polynomial.
#include <algorithm>
#include <vector>

#include "contact/piecewise_cubic.hpp"
#include "contact/stem_section.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

class VirginCurve {
 public:
  /// Measured per-contact table (d_i m, f_i N/m): monotone PCHIP through the points; beyond
  /// the last point linear with the interpolant's end slope; if d_0 > 0, a straight line from
  /// (0, 0) to the first point. Refuses (InputError at `where`, keys "<where>.deformation" /
  /// "<where>.force_per_length") fewer than 2 points, unequal lengths, d < 0, d not strictly
  /// increasing, f < 0, f decreasing, non-finite values.
  static VirginCurve from_table(const std::vector<double>& deformation,
                                const std::vector<double>& force_per_length,
                                const SourceRef& where);

  /// Plate-test data as measured: gap reduction Delta (m), plate force F (N) on a sample of
  /// length L_s (m). Both plates carry the same force per length; each contact takes half the
  /// gap reduction, so per contact f(d) = F(2 d) / L_s (physics.md §2): the table
  /// (Delta_i / 2, F_i / L_s). Keys "<where>.gap_reduction", ".force", ".sample_length".
  static VirginCurve from_plate_test(const std::vector<double>& gap_reduction,
                                     const std::vector<double>& force, double sample_length,
                                     const SourceRef& where);

  /// Parametric curve (physics.md §2), d_touch must be set (> 0). Formula: the piecewise
  /// linear "corner" curve
  ///   elastic      f = k_e d                              0     <= d <= d_y = f_y / k_e
  ///   plateau      f = f_y + k_p (d - d_y)                d_y   <= d <= d_touch
  ///   densified    f = f(d_touch) + k_d (d - d_touch)     d     >= d_touch
  /// with each corner c (slope s1 -> s2) replaced on [c - w, c + w] by the quadratic
  ///   f = L1(c - w) + s1 u + (s2 - s1) u^2 / (4 w),   u = d - (c - w),
  /// which matches value and slope of both lines at c -/+ w (C1) and has a slope between s1 and
  /// s2 (monotone). Half-widths: w_y = 0.2 min(d_y, d_touch - d_y) at the yield corner,
  /// w_t = 0.2 (d_touch - d_y) at the touch corner (the two blends never overlap). At the
  /// corner itself the force is (s1 - s2) w / 4 below the corner of the lines (about 5% of f_y
  /// for w_y = 0.2 d_y). If d_y >= d_touch there is no plateau: one corner at d_touch from k_e
  /// to k_d with w = 0.2 d_touch. Keys "<where>.k_e" etc.: k_e > 0, f_y > 0, k_p >= 0,
  /// k_d >= 0, d_touch > 0.
  static VirginCurve from_curve(const CurveSpec& curve, const SourceRef& where);

  /// Ring-theory defaults (physics.md §2) for a tube of outer radius R = D/2 and wall t:
  ///   k_e = 1.12 E_hoop (t/R)^3   (thin ring between two plates: F/(Delta L) = 0.56 E (t/R)^3,
  ///                                 each contact takes half the gap: twice the stiffness)
  ///   f_y = sigma_y t^2 / R       (four-hinge collapse)
  ///   k_p = 0.02 k_e              (our choice: nearly flat plateau, keeps the tangent > 0)
  ///   d_touch = (D - 2 t) / 2     (inner walls touch once the gap closed by D - 2t)
  ///   k_d = 50 k_e                (our choice: crushed walls, much stiffer than the ring)
  /// E_hoop = material.hoop_modulus, else youngs_modulus; sigma_y = material.yield_stress, else
  /// kDefaultYieldRatio * E_hoop. Any non-zero field of `overrides` replaces its default.
  /// Refuses a missing modulus (key "<material>.youngs_modulus") and a bad section
  /// (`where` key "outer_diameter"/"wall_thickness": D > 0, 0 < t <= D/2).
  static CurveSpec derived_curve(const CurveSpec& overrides, const StemSection& section,
                                 const MaterialSpec& material, const SourceRef& where);
  static constexpr double kDefaultYieldRatio = 0.01;   // sigma_y / E_hoop when not given
  static constexpr double kPlateauRatio = 0.02;        // k_p / k_e
  static constexpr double kDensificationRatio = 50.0;  // k_d / k_e

  /// Any LoadingSpec form; `where` is the loading block. Form::None means Derived. For Curve
  /// and Derived, d_touch = 0 means (D - 2t)/2, and d_touch >= D is refused (key
  /// "<where>.curve.d_touch").
  static VirginCurve from_loading(const LoadingSpec& loading, const StemSection& section,
                                  const MaterialSpec& material, const SourceRef& where);

  /// f_v(d), N/m; 0 for d < 0 (no contact).
  double force(double d) const { return d < 0.0 ? 0.0 : shape_.value(d); }
  /// df_v/dd, N/m^2; 0 for d < 0.
  double slope(double d) const { return d < 0.0 ? 0.0 : shape_.slope(d); }
  /// Integral of f_v from 0 to d, J/m (exact for the interpolant); 0 for d <= 0.
  double energy(double d) const { return d <= 0.0 ? 0.0 : shape_.integral(d); }
  /// force(d), slope(d) and energy(d) at once (one knot search).
  PiecewiseCubic::Sample sample(double d) const {
    if (d < 0.0) return {};
    PiecewiseCubic::Sample s = shape_.sample(d);
    if (d == 0.0) s.integral = 0.0;
    return s;
  }
  /// Largest slope on [0, d_limit], N/m^2 (for the time step).
  double max_slope(double d_limit) const { return shape_.max_slope(std::max(d_limit, 0.0)); }

  /// sup{d >= 0 : f_v(d) = 0}, m (a table may start with zeros); -1 if f_v(0) > 0.
  double zero_force_end() const { return zero_force_end_; }

  const PiecewiseCubic& shape() const { return shape_; }

 private:
  explicit VirginCurve(PiecewiseCubic shape);
  PiecewiseCubic shape_;         // starts at d = 0
  double zero_force_end_ = 0.0;  // m
};

}  // namespace stemsim
