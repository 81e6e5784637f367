#pragma once
// The works the energy ledger books from forces that are not derived from a stored energy
// (physics.md §5): damping (contact normal damping, joint dampers, global drag), friction and
// the external loads (gravity, point loads), booked half kick by half kick.
//
// Velocity Verlet changes a segment's kinetic energy only in its kicks: a kick of length h
// with the force F (and torque T) turns v_b into v_b + F h / m, omega_b into omega_b + I^-1 T h
// (the orientation fixed), and adds exactly
//   dK = F . (v_b + F h / (2 m)) h + T . (omega_b + I^-1 T h / 2) h,
// which is the sum over the force's categories of F_c . (v_b + v_a) / 2 h + T_c . (...) h. So
// each category's work on the segments is booked per half kick with its own force: the force
// of step n in the second half kick of step n and in the first half kick of step n + 1. The
// contact stage and the body-force and joint stages give the powers at the velocities the
// forces were computed with (the half-step velocity), which take the machine links' side of
// a contact at the links' exact velocity; their segment side is replaced by the kicks' work.
// Booked from the half-step powers alone, the balance error grew linearly with the step
// (F_c . F dt^2 / (2 m) per step left out); per half kick it is the integrator's own.
// (Not quite "only in its kicks" for a stem tumbling off its principal axes: the drift turns
// its inertia relative to L, and 1/2 L . I(q)^-1 L changes at second order in the step, the
// rotation scheme's own error: a 50 mm straw spinning at (300, 40, 0) rad/s in a drag, dt
// 1e-5 s, leaves 0.2 % of its energy open over 5000 steps. Measured 2026-12-18, not changed.)
#include "model/booked_forces.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// Work (J) of each category on the segments, or its rate (W).
struct CategoryWork {
  double damping = 0.0;
  double friction = 0.0;
  double external = 0.0;
};

/// The work (J) of each category in a kick of length h with the state's total forces
/// (state.force, state.torque): `after_kick` false: the kick is still to come and the state
/// holds the velocities before it; true: the kick has been made (v_b = v - F h / m,
/// omega_b = omega - I^-1 T h at the state's orientation).
CategoryWork kick_work(const Model& model, const State& state, const BookedForces& booked, double h,
                       bool after_kick);

/// What one pass over the segments gives for a step's second half: with the state at the
/// half-step velocities (v, omega) before the second half kick of length h, per category
/// `at_velocity` = sum F_c . v + T_c . omega (W: the segment side of the stages' powers), `at_kick_start` = the same at
/// omega' = I(q)^-1 L (the kick's start: the orientation has drifted since omega was set) and
/// `along_kick` = sum F_c . dv + T_c . d(omega) (W) with dv = F h / m, d(omega) = I(q)^-1 T h.
/// Both half kicks that the step's forces act in follow (a kick changes v and L linearly in h):
///   second half kick (h):      h (at_kick_start + along_kick / 2)
///   next first half kick (h'): h' (at_kick_start + along_kick + (h' / h) along_kick / 2).
struct SecondHalfSums {
  CategoryWork at_velocity, at_kick_start, along_kick;
  CategoryWork second_half_kick(double h) const;
  CategoryWork next_first_half_kick(double h, double h_next) const;
};
SecondHalfSums second_half_sums(const Model& model, const State& state, const BookedForces& booked, double h);

}  // namespace stemsim
