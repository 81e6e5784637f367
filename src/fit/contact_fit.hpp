#pragma once
// `stemsim fit` as a library call: a measured compression test in, the per-contact plastic
// law (interface.md contact parameter block) and its fit quality out.
//   measured (Delta m, F N) --ContactMapping--> per contact (d m, f N/m)
//   split_branches(d) -> virgin points -> fit_virgin_curve -> CurveSpec
//   unloading/reloading branches -> fit_plasticity -> PlasticitySpec
//   replay of the fitted PlasticCurveSet on the whole history -> predicted F, R^2, RMSE
//   (overall and per branch)
//   a sudden force drop on loading (damage_detection.hpp) -> crack_deformation; the points
//   before it give the intact set, those after it the damaged set (physics.md §2 "Damage")
#include <string>
#include <vector>

#include "fit/branches.hpp"
#include "fit/contact_mapping.hpp"
#include "fit/fit_quality.hpp"
#include "fit/measurement.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

struct FitOptions {
  ContactMapping mapping;       // test kind and sample length L (m)
  double outer_diameter = 0.0;  // m, 0 = not given
  double wall_thickness = 0.0;  // m, 0 = not given
};

/// Damage seen in the data: a crack and, when enough points follow it, the damaged set.
struct DamageFit {
  bool found = false;
  double crack_deformation = 0.0;   // m, per contact: at the force peak before the drop
  double relative_drop = 0.0;       // (F_peak - F_after) / F_peak
  bool damaged_set = false;         // curve/plasticity below were fitted
  bool damaged_plasticity = false;  // plasticity from unloading after the crack (else intact's)
  CurveSpec curve;                  // damaged virgin curve (fitted on d > crack_deformation)
  PlasticitySpec plasticity;
};

/// Fit quality of one branch of the record (N).
struct BranchQuality {
  BranchKind kind = BranchKind::Virgin;
  FitQuality quality;
};

struct ContactFit {
  CurveSpec curve;               // per contact
  PlasticitySpec plasticity;     // elastic_limit m, lambda_p, unload_exponent
  CurveSpec curve_se;            // standard errors of the fitted fields (0 = not fitted)
  PlasticitySpec plasticity_se;  // standard errors of elastic_limit, lambda_p, unload_exponent
  DamageFit damage;
  bool touch_fitted = false;  // d_touch, k_d from the data (else defaults, see notes)
  bool plasticity_fitted = false;
  FitQuality virgin;   // N: virgin points against the fitted virgin curve
  FitQuality overall;  // N: every point against the replayed law
  // The virgin curve (all virgin points, against the replayed law), then every unloading and
  // reloading branch in recording order.
  std::vector<BranchQuality> branch_quality;
  std::vector<Branch> branches;         // on the measured points
  std::vector<double> predicted_force;  // N at each measured point (replayed law)
  std::vector<double> displacement;     // m, as used (sign-corrected)
  std::vector<double> force;            // N, as used (sign-corrected)
  int cycles = 0;                       // unloading branches
  std::vector<std::string> notes;       // assumptions and what was not fitted
};

/// Throws InputError naming the measurement file when the data cannot be fitted (no
/// compressive force, fewer than 5 virgin points).
ContactFit fit_contact(const Measurement& measurement, const FitOptions& options);

}  // namespace stemsim
