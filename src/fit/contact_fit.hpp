#pragma once
// `stemsim fit` as a library call: a measured compression test in, the per-contact plastic
// law (interface.md contact parameter block) and its fit quality out.
//   measured (Delta m, F N) --ContactMapping--> per contact (d m, f N/m)
//   split_branches(d) -> virgin points -> fit_virgin_curve -> CurveSpec
//   unloading/reloading branches -> fit_plasticity -> PlasticitySpec
//   replay of the fitted PlasticCurveSet on the whole history -> predicted F, R^2, RMSE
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

struct ContactFit {
  CurveSpec curve;            // per contact
  PlasticitySpec plasticity;  // elastic_limit m, lambda_p, unload_exponent
  bool touch_fitted = false;  // d_touch, k_d from the data (else defaults, see notes)
  bool plasticity_fitted = false;
  FitQuality virgin;                    // N: virgin points against the fitted virgin curve
  FitQuality overall;                   // N: every point against the replayed law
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
