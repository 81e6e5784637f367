#pragma once
// Per segment, the forces and torques of this step whose work the energy ledger books from
// their powers (physics.md §5): damping (contact normal damping, joint dampers, global drag),
// friction, and the external loads (gravity, point loads). The powers are evaluated at the
// velocities the forces are computed with, the half-step velocity v_{n+1/2} of velocity
// Verlet; the scheme's own work of a force is F . v_{n+1} dt (sim/work_booking.hpp), so the
// ledger adds the difference, which needs each category's force per segment.
#include <cstddef>
#include <vector>

#include "core/vec.hpp"

namespace stemsim {

struct BookedForces {
  struct Category {
    std::vector<Vec3> force;   // N, world, per segment
    std::vector<Vec3> torque;  // N m about the segment's centre
    void reset(std::size_t segments) {
      force.assign(segments, Vec3::Zero());
      torque.assign(segments, Vec3::Zero());
    }
  };
  Category damping, friction, external;
  void reset(std::size_t segments) {
    damping.reset(segments);
    friction.reset(segments);
    external.reset(segments);
  }
};

}  // namespace stemsim
