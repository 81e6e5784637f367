#pragma once
// From what a compression test measures to the per-contact law (physics.md §2).
//   plate:      a stem of length L between two flat plates. Both contacts carry the same force
//               per length and share the gap reduction Delta: d = Delta / 2, f = F / L.
//   stem-stem:  two identical stems pressed together along a contact length L; the measured
//               displacement is their overlap (approach of the axes) delta. The stems deform in
//               series with equal force (f_1(d_1) = f_2(d_2), d_1 + d_2 = delta), so each takes
//               d = delta / 2 and f = F / L. The law fitted is that of ONE stem of the pair, the
//               one the simulator splits the overlap with (series_split.hpp). For crossing
//               stems L is the effective contact length the user gives.
// Both kinds thus share the factors; they differ in what the displacement column means.
#include <string_view>

namespace stemsim {

enum class TestKind { Plate, StemStem };

/// "plate" / "stem-stem".
std::string_view test_kind_name(TestKind kind);

struct ContactMapping {
  TestKind kind = TestKind::Plate;
  double sample_length = 0.0;  // m, contact length L

  /// Per-contact deformation d (m) from the measured displacement (m).
  double deformation(double displacement) const { return 0.5 * displacement; }
  /// Measured displacement (m) from a per-contact deformation d (m).
  double displacement(double deformation) const { return 2.0 * deformation; }
  /// Force per contact length f (N/m) from the measured force F (N).
  double force_per_length(double force) const { return force / sample_length; }
  /// Measured force F (N) from a force per length f (N/m).
  double force(double force_per_length) const { return force_per_length * sample_length; }
};

}  // namespace stemsim
