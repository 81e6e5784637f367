#pragma once
// Damage seen in a compression test (physics.md §2 "Damage"): when a stem's wall cracks, the
// force drops suddenly while the plates keep closing. On the virgin loading points
// (displacement past every earlier value, in recording order) a crack is where the median
// force of the next `points` points lies more than `drop` below the median of the `points`
// up to here, within a displacement window of `window` of the displacement range, and the
// force there is at least `floor` of the largest force. The fall must also exceed 8 times the
// noise level (estimated from second differences), so noise does not look like a crack. The
// crack is the highest point around the fall; the crack deformation is the per-contact
// deformation there.
#include <cstddef>
#include <optional>
#include <vector>

#include "fit/branches.hpp"

namespace stemsim {

struct ForceDrop {
  std::size_t peak = 0;        // index of the last point before the fall (the crack)
  std::size_t bottom = 0;      // index of the lowest point after the fall (within the window)
  double relative_drop = 0.0;  // (F_peak - F_bottom) / F_peak
};

struct DropOptions {
  double drop = 0.05;      // fraction of the force before the fall
  double window = 0.03;    // fraction of the displacement range
  double floor = 0.05;     // fraction of the largest force
  std::size_t points = 5;  // points in each median
};

/// The first sudden force drop on the virgin branches of (x, F) (any units), if any.
std::optional<ForceDrop> find_force_drop(const std::vector<double>& x,
                                         const std::vector<double>& force,
                                         const std::vector<Branch>& branches,
                                         const DropOptions& options = {});

}  // namespace stemsim
