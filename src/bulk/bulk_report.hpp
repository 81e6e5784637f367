#pragma once
// What a bulk run reports (interface.md "Bulk, baler and restart"): the final density, the
// Faborode-O'Callaghan fit over the loading part, the relaxation of every hold that follows a
// compression, and two plots (pressure vs density with the fit; pressure vs time in a hold).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stemsim {

/// The bulk columns of sensors.csv, one entry per record.
struct BulkSeries {
  std::vector<double> time;      // s
  std::vector<double> density;   // kg/m^3
  std::vector<double> pressure;  // Pa
  std::vector<int> phase;        // index of the phase the record belongs to
  std::vector<char> pressing;    // 1 while the machine motions run
  void add(double t, double rho, double p, int phase_index, bool running) {
    time.push_back(t);
    density.push_back(rho);
    pressure.push_back(p);
    phase.push_back(phase_index);
    pressing.push_back(running ? 1 : 0);
  }
};

/// Pressure relaxation in one hold phase (motions held after pressing).
struct Relaxation {
  std::string phase;
  double start = 0.0, end = 0.0;                    // s
  double start_pressure = 0.0, end_pressure = 0.0;  // Pa
  double remaining = 0.0;   // end / start pressure
  double half_time = -1.0;  // s from the start until half the drop (start - end) had happened
  double density = 0.0;     // kg/m^3, during the hold
};

/// Holds (phases whose records do not press) that follow a pressing record.
std::vector<Relaxation> relaxations(const BulkSeries& series,
                                    const std::vector<std::string>& phase_names);

/// summary.json keys: `bulk_density`, `faborode: {K0, b, rho0, r2, rmse, points, density_min,
/// density_max}` (omitted when the loading part is too short to fit), `relaxation: [...]`,
/// `bulk: {peak_pressure, ...}`.
nlohmann::json bulk_summary(const BulkSeries& series, const std::vector<std::string>& phase_names);

/// bulk_pressure_density.svg (and bulk_relaxation.svg when there is a hold) in `out_dir`.
void write_bulk_plots(const std::filesystem::path& out_dir, const BulkSeries& series,
                      const std::vector<std::string>& phase_names);

}  // namespace stemsim
