#pragma once
// Synthetic testing-machine exports generated from a known law (physics.md §2), for checking
// that `stemsim fit` recovers it: plate force F = f(d, d_max) L at gap reduction 2 d along
// load–unload cycles, plus a little deterministic noise.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "contact/plastic_curve_set.hpp"
#include "contact/virgin_curve.hpp"

namespace stemsim::test {

struct SyntheticTest {
  CurveSpec curve;
  PlasticitySpec plasticity;
  double sample_length = 0.01;        // m
  std::vector<double> amplitudes_mm;  // peak gap reductions of the cycles, mm
  bool unload = true;                 // each cycle goes back to zero gap reduction
  double step_mm = 0.004;             // gap reduction between rows, mm
  double noise_N = 0.0;               // force noise amplitude (uniform in +-noise), N
  double velocity_mm_s = 0.1;         // crosshead speed, for the time column
};

/// Known wheat-on-steel law (machines/plate-press/wheat-steel.yaml).
inline SyntheticTest wheat_steel_cycles() {
  SyntheticTest t;
  t.curve = CurveSpec{9.0e6, 600.0, 2.0e4, 1.25e-3, 5.0e9};
  t.plasticity.elastic_limit = 6.0e-5;
  t.plasticity.lambda_p = 0.6;
  t.plasticity.unload_exponent = 2.0;
  t.amplitudes_mm = {0.4, 0.8, 1.2};
  t.noise_N = 0.02;
  return t;
}

struct SyntheticRows {
  std::vector<double> time_s, gap_mm, force_N;
};

inline SyntheticRows synthetic_rows(const SyntheticTest& t) {
  const PlasticCurveSet law(VirginCurve::from_curve(t.curve, SourceRef{}), t.plasticity);
  SyntheticRows rows;
  std::uint64_t state = 12345;  // 64-bit LCG (Knuth MMIX): the same noise everywhere
  auto noise = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return t.noise_N * (2.0 * double(state >> 11) / double(1ULL << 53) - 1.0);
  };
  double d_max = 0.0;  // m, per contact
  auto add = [&](double gap_mm) {
    const double d = 0.5 * gap_mm * 1e-3;  // per contact, physics.md §2
    const double f = law.force(d, d_max);  // N/m
    d_max = std::max(d_max, d);
    rows.time_s.push_back(double(rows.gap_mm.size()) * t.step_mm / t.velocity_mm_s);
    rows.gap_mm.push_back(gap_mm);
    rows.force_N.push_back(f * t.sample_length + noise());
  };
  for (const double a : t.amplitudes_mm) {
    const int n = int(std::lround(a / t.step_mm));
    for (int i = 0; i <= n; ++i) add(a * i / n);
    if (t.unload)
      for (int i = n - 1; i >= 0; --i) add(a * i / n);
  }
  return rows;
}

/// CSV text with the given header and unit factors (value in file = SI value / factor).
inline std::string synthetic_csv(const SyntheticRows& rows,
                                 const std::string& header = "Time (s),Extension (mm),Load (N)",
                                 double length_factor = 1e-3, double force_factor = 1.0,
                                 char separator = ',') {
  std::string text = header + "\n";
  for (std::size_t i = 0; i < rows.gap_mm.size(); ++i)
    text += fmt::format("{:.6f}{}{:.9g}{}{:.9g}\n", rows.time_s[i], separator,
                        rows.gap_mm[i] * 1e-3 / length_factor, separator,
                        rows.force_N[i] / force_factor);
  return text;
}

}  // namespace stemsim::test
