#pragma once
// The tube cross-section a contact law needs (physics.md §1: outer radius R = D/2, wall t).

namespace stemsim {

struct StemSection {
  double outer_diameter = 0.0;  // m, D
  double wall_thickness = 0.0;  // m, t
};

}  // namespace stemsim
