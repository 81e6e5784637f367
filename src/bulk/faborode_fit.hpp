#pragma once
// Faborode-O'Callaghan pressure-density law of a compressed fibrous bulk (physics.md §6):
//   P(rho) = (K0 / b) (exp(b (rho - rho0)) - 1)
// K0 (Pa m^3/kg = the slope dP/drho at rho0), b (m^3/kg), rho0 (kg/m^3, where P = 0), fitted by
// Levenberg-Marquardt (Eigen's unsupported LevenbergMarquardt through fit/least_squares.hpp).
#include <cstddef>
#include <vector>

namespace stemsim {

/// Pa.
double faborode_pressure(double K0, double b, double rho0, double rho);

struct FaborodeFit {
  bool ok = false;    // false: too few points (< 4) or no rising pressure
  double K0 = 0.0;    // Pa m^3/kg
  double b = 0.0;     // m^3/kg
  double rho0 = 0.0;  // kg/m^3
  double r2 = 0.0;    // coefficient of determination of P on the fitted points
  double rmse = 0.0;  // Pa
  int points = 0;
};

/// Least squares of P on (rho, P) pairs (residuals relative to the largest |P|).
FaborodeFit fit_faborode(const std::vector<double>& rho, const std::vector<double>& pressure);

/// The loading part of a record for the fit: indices of the samples (in order) that are
/// `loading[i]` (the machine pressing), reach a new largest density, and come at or after the
/// first with a pressure above `onset` x the largest pressure of those samples (the plate
/// touching the bed; before it P = 0 and the law does not apply).
std::vector<std::size_t> loading_samples(const std::vector<double>& rho,
                                         const std::vector<double>& pressure,
                                         const std::vector<char>& loading, double onset = 0.01);

}  // namespace stemsim
