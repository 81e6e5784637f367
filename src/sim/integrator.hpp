#pragma once
// Explicit velocity-Verlet (kick-drift-kick) for translation and rotation (physics.md §5).
// Rotation: the world-frame angular momentum L is the primary state, kicked by the torque;
// omega = R I^-1 R^T L; the orientation is advanced by the exact exponential map
// q <- exp(omega dt) q. With internal forces in action-reaction pairs this conserves the
// total angular momentum to round-off.
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// v += F dt_half / m, L += tau dt_half; then omega from L.
void kick(const Model& model, State& state, double dt_half);

/// x += v dt, q <- exp(omega dt) q.
void drift(const Model& model, State& state, double dt);

/// omega = R I^-1 R^T L for every segment.
void update_angular_velocity(const Model& model, State& state);

/// L = R I R^T omega, used once when a state is built from angular velocities.
void angular_momentum_from_velocity(const Model& model, State& state);

/// Kinetic energy (J): sum of m v^2 / 2 + omega . L / 2.
double kinetic_energy(const Model& model, const State& state);

}  // namespace stemsim
