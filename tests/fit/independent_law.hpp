#pragma once
// A known plastic contact law written out by hand, independently of the fitter's code (no
// VirginCurve, PlasticCurveSet or ContactMapping), and plate-test records made from it with
// the plate geometry Delta = 2 d, F = f L (physics.md §2). The virgin curve is the same
// definition as the simulator's parametric curve (virgin_curve.hpp): the corner lines
//   f = k_e d (d <= d_y = f_y / k_e),  f_y + k_p (d - d_y) (to d_touch),  then slope k_d,
// with each corner c (slope s1 -> s2) rounded on [c - w, c + w] by
//   f = L1(c - w) + s1 u + (s2 - s1) u^2 / (4 w),  u = d - (c - w),
// w_y = 0.2 min(d_y, d_touch - d_y), w_t = 0.2 (d_touch - d_y). Unloading/reloading below
// d_max: f_u = f_v(d_max) ((d - d_p) / (d_max - d_p))^n_u, d_p = lambda_p (d_max - d_el).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace stemsim::test {

struct KnownLaw {
  double k_e = 9.0e6, f_y = 600.0, k_p = 4.0e5, d_touch = 5.0e-4, k_d = 5.0e6;  // N/m^2, N/m, m
  double elastic_limit = 6.0e-5, lambda_p = 0.6, unload_exponent = 2.0;         // m, -, -
  // Damage (optional): past d_crack the virgin force is multiplied by `damaged_factor`.
  double d_crack = 0.0, damaged_factor = 1.0;
};

/// Corner line through (c, y_c) with slopes s1 before and s2 after c, rounded on +-w.
inline double rounded_corner(double d, double c, double y_c, double s1, double s2, double w) {
  if (d <= c - w) return y_c + s1 * (d - c);
  if (d >= c + w) return y_c + s2 * (d - c);
  const double u = d - (c - w);
  return y_c - s1 * w + s1 * u + (s2 - s1) * u * u / (4.0 * w);
}

/// f_v(d), N/m (header formula; d_y < d_touch assumed).
inline double known_virgin(const KnownLaw& k, double d) {
  if (d <= 0.0) return 0.0;
  const double d_y = k.f_y / k.k_e;
  const double w_y = 0.2 * std::min(d_y, k.d_touch - d_y), w_t = 0.2 * (k.d_touch - d_y);
  const double y_t = k.f_y + k.k_p * (k.d_touch - d_y);  // corner line at d_touch
  double f = 0.0;
  if (d < 0.5 * (d_y + k.d_touch))
    f = rounded_corner(d, d_y, k.f_y, k.k_e, k.k_p, w_y);
  else
    f = rounded_corner(d, k.d_touch, y_t, k.k_p, k.k_d, w_t);
  if (k.d_crack > 0.0 && d > k.d_crack) f *= k.damaged_factor;
  return f;
}

/// f(d, d_max), N/m: the virgin curve at and past d_max, and below it while d_max has not
/// passed the elastic limit (physics.md §3: elastic, no hysteresis), else the unloading branch.
inline double known_force(const KnownLaw& k, double d, double d_max) {
  if (d >= d_max || d_max <= k.elastic_limit) return known_virgin(k, d);
  const double d_p = std::max(0.0, k.lambda_p * (d_max - k.elastic_limit));
  if (d <= d_p) return 0.0;
  return known_virgin(k, d_max) * std::pow((d - d_p) / (d_max - d_p), k.unload_exponent);
}

struct PlateRecord {
  std::vector<double> time_s, gap_m, force_N;
};

struct PlateTestPlan {
  double sample_length = 0.01;                                 // m
  std::vector<double> amplitudes_mm{0.5, 0.8, 1.0, 1.2, 1.4};  // peak gap reductions, mm
  double step_mm = 0.004;                                      // gap reduction between rows, mm
  double noise = 0.01;  // Gaussian force noise, sd as a fraction of the peak
  std::uint64_t seed = 12345;
  double velocity_mm_s = 0.1;  // crosshead, for the time column
};

/// Load to each amplitude and back to zero gap reduction; F = f(Delta / 2, d_max) L + noise.
inline PlateRecord plate_record(const KnownLaw& k, const PlateTestPlan& plan) {
  PlateRecord r;
  double d_max = 0.0, peak = 0.0;
  auto add = [&](double gap_mm) {
    const double d = 0.5 * gap_mm * 1e-3;                                // per contact: Delta = 2 d
    r.force_N.push_back(known_force(k, d, d_max) * plan.sample_length);  // F = f L
    d_max = std::max(d_max, d);
    r.time_s.push_back(double(r.gap_m.size()) * plan.step_mm / plan.velocity_mm_s);
    r.gap_m.push_back(gap_mm * 1e-3);
    peak = std::max(peak, r.force_N.back());
  };
  for (const double a : plan.amplitudes_mm) {
    const int n = int(std::lround(a / plan.step_mm));
    for (int i = 0; i <= n; ++i) add(a * i / n);
    for (int i = n - 1; i >= 0; --i) add(a * i / n);
  }
  std::uint64_t state = plan.seed;  // 64-bit LCG (Knuth MMIX) and Box–Muller
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double(state >> 11) + 0.5) / double(1ULL << 53);
  };
  for (double& f : r.force_N) {
    const double g =
        std::sqrt(-2.0 * std::log(uniform())) * std::cos(6.283185307179586 * uniform());
    f += plan.noise * peak * g;
  }
  return r;
}

/// CSV text: "Time (s),<gap header>,<force header>", gap and force divided by their factors.
inline std::string plate_csv(const PlateRecord& r, const std::string& gap_header = "Extension (mm)",
                             double gap_factor = 1e-3, const std::string& force_header = "Load (N)",
                             double force_factor = 1.0) {
  std::string text = "Time (s)," + gap_header + "," + force_header + "\n";
  for (std::size_t i = 0; i < r.gap_m.size(); ++i)
    text += fmt::format("{:.6f},{:.10g},{:.10g}\n", r.time_s[i], r.gap_m[i] / gap_factor,
                        r.force_N[i] / force_factor);
  return text;
}

}  // namespace stemsim::test
