#pragma once
// Shared helpers of the contact tests: brute-force integration and InputError checks.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/input_error.hpp"
#include "scenario/scenario.hpp"

namespace stemsim::test {

/// Composite Simpson rule with n (even) panels.
inline double simpson(const std::function<double(double)>& f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

/// Runs `build`, expects an InputError whose message is exactly `message`.
inline void expect_input_error(const std::function<void()>& build, const std::string& message) {
  try {
    build();
    ADD_FAILURE() << "no InputError; expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

/// A source reference as the YAML reader would fill it for a contact block.
inline SourceRef contact_source() {
  return SourceRef{"wheat-steel.yaml", 12, "materials.wheat.contact.steel"};
}

/// The wheat-steel virgin curve of machines/plate-press (N/m^2, N/m, N/m^2, m, N/m^2).
inline CurveSpec wheat_steel_curve() {
  CurveSpec c;
  c.k_e = 9.0e6;
  c.f_y = 600;
  c.k_p = 2.0e4;
  c.d_touch = 1.25e-3;
  c.k_d = 5.0e9;
  return c;
}

}  // namespace stemsim::test
