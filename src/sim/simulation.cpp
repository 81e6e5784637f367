#include "sim/simulation.hpp"

#include <cmath>
#include <fmt/format.h>

#include "sim/adaptive_step.hpp"
#include "sim/body_forces.hpp"
#include "sim/integrator.hpp"
#include "sim/machine_dynamics.hpp"
#include "sim/work_booking.hpp"

namespace stemsim {

Simulation::Simulation(std::shared_ptr<const Model> model, State initial)
    : model_(std::move(model)), state_(std::move(initial)) {
  contacts_ = make_contact_stage(*model_);
  start();
}

Simulation::Simulation(std::shared_ptr<const Model> model, State initial,
                       const ContactHistory& carried)
    : model_(std::move(model)), state_(std::move(initial)) {
  contacts_ = make_contact_stage(*model_);
  if (contacts_) contacts_->carry_stem_springs(carried);
  start();
}

Simulation::Simulation(std::shared_ptr<const Model> model, SimulationSnapshot snapshot)
    : model_(std::move(model)), state_(std::move(snapshot.state)) {
  contacts_ = make_contact_stage(*model_);
  if (contacts_) contacts_->restore(*model_, state_, snapshot.contacts);
}

Simulation::Simulation(std::shared_ptr<const Model> model, SimulationSnapshot snapshot, Grown)
    : model_(std::move(model)), state_(std::move(snapshot.state)) {
  contacts_ = make_contact_stage(*model_);
  if (contacts_) contacts_->carry_grown(snapshot.contacts);
  // The forces of now for the next half kick; dt = 0 books no work, and the ledger (with its
  // initial energy) is the old run's.
  const EnergyLedger carried = state_.energy;
  compute_forces(0.0);
  state_.energy = carried;
  choose_next_step();
  set_pending_work();  // the next half kick's work with the grown model's forces
}

void Simulation::start() {
  // Forces at the start for the first half kick, and the initial energy.
  compute_forces(0.0);
  state_.energy.kinetic = kinetic_energy(*model_, state_);
  state_.energy.initial_total = state_.energy.kinetic + state_.energy.elastic();
  state_.time_step = 0.0;  // an adaptive first step from the state alone
  choose_next_step();
  set_pending_work();
}

void Simulation::book_work(const CategoryWork& w, double factor) {
  EnergyLedger& e = state_.energy;
  e.dissipated_damping -= factor * w.damping;
  e.friction_work -= factor * w.friction;
  e.external_work += factor * w.external;
}

void Simulation::set_pending_work() {
  set_pending_work(kick_work(*model_, state_, booked_, 0.5 * state_.time_step, false));
}

void Simulation::set_pending_work(const CategoryWork& w) {
  state_.energy.pending_damping = w.damping;
  state_.energy.pending_friction = w.friction;
  state_.energy.pending_external = w.external;
}

void Simulation::book_pending_work() {
  EnergyLedger& e = state_.energy;
  book_work({e.pending_damping, e.pending_friction, e.pending_external}, 1.0);
  e.pending_damping = e.pending_friction = e.pending_external = 0.0;
}

void Simulation::choose_next_step() {
  if (!model_->adaptive_time_step) {
    state_.time_step = model_->time_step;
    return;
  }
  static const std::vector<double> none;
  const AdaptiveStep next = adaptive_time_step(model_->step_bounds,
                                               contacts_ ? contacts_->contact_lambda() : none,
                                               state_.time_step);
  // Nothing bounds it (no spring, no contact law): the auto step.
  state_.time_step = std::isfinite(next.step) ? next.step : model_->time_step;
  state_.stable_limit_now = next.limit_now;
}

SimulationSnapshot Simulation::snapshot() const {
  SimulationSnapshot s;
  s.state = state_;
  if (contacts_) s.contacts = contacts_->history();
  return s;
}

Simulation::~Simulation() = default;

const std::vector<LinkLoad>& Simulation::link_loads() const {
  static const std::vector<LinkLoad> none;
  return contacts_ ? contacts_->link_loads() : none;
}

const std::vector<Eigen::Isometry3d>& Simulation::link_poses() const {
  static const std::vector<Eigen::Isometry3d> none;
  return contacts_ ? contacts_->link_poses() : none;
}

double Simulation::residual_deformation(int station) const {
  return contacts_ ? contacts_->residual_deformation(*model_, state_, station) : 0.0;
}

double Simulation::plastic_work() const {
  return contacts_ ? contacts_->plastic_work(*model_, state_) : 0.0;
}

double Simulation::plastic_work_from_forces() const {
  return contacts_ ? contacts_->plastic_work_from_forces() : 0.0;
}

void Simulation::compute_forces(double dt) {
  const Model& m = *model_;
  State& s = state_;
  std::fill(s.force.begin(), s.force.end(), Vec3::Zero());
  std::fill(s.torque.begin(), s.torque.end(), Vec3::Zero());
  EnergyLedger& e = s.energy;
  booked_.reset(m.segments.size());

  if (contacts_) {
    // Machine, broadphase and narrowphase stages are timed inside the contact stage.
    const ContactPower p = contacts_->compute(m, s, timer_, dt, &booked_);
    e.external_work += p.machine_work;
    e.dissipated_damping += p.damping * dt;
    // Spring friction stores energy in its springs: the dissipated part is its work less that.
    e.friction_work += p.friction * dt;
    e.elastic_friction = p.tangential_energy;
    e.elastic_contacts = p.elastic_energy;
  }
  timer_.time(Stage::Joints, [&] {
    apply_joint_forces(m, s, joint_results_, &booked_.damping);
    double stored = 0.0, dissipating = 0.0;
    for (const JointResult& r : joint_results_) {
      stored += r.energy;
      dissipating += r.damping_power;
    }
    e.elastic_joints = stored;
    e.dissipated_damping += dissipating * dt;
  });
  timer_.time(Stage::BodyForces, [&] {
    const BodyForcePower p = apply_body_forces(m, s, &booked_);
    e.external_work += p.external * dt;
    e.dissipated_damping += p.damping * dt;
  });
  // Load-driven machine joints: their law, the stems' load on their links at this pose,
  // gravity (machine_dynamics.hpp). The stems' ledger books the machine's work as external.
  if (contacts_) load_driven_forces(m, s, contacts_->link_loads(), contacts_->link_poses());
}

void Simulation::step() {
  const Model& m = *model_;
  const double dt = state_.time_step;
  state_.shortest_step = state_.step == 0 || state_.shortest_step == 0.0 ? dt : std::min(state_.shortest_step, dt);
  state_.longest_step = std::max(state_.longest_step, dt);
  timer_.time(Stage::Integrate, [&] {
    kick(m, state_, 0.5 * dt);
    kick_machine(m, state_, 0.5 * dt);
    book_pending_work();
    drift(m, state_, dt);
    drift_machine(m, state_, dt);
  });
  state_.time += dt;
  if (state_.motions_running) state_.motion_time += dt;
  ++state_.step;
  compute_forces(dt);
  SecondHalfSums second_half;  // both half kicks this step's forces act in
  timer_.time(Stage::Integrate, [&] {
    // The stages booked their powers at the velocities of now; the segments' side of them is
    // booked by the kicks instead (sim/work_booking.hpp): this half kick now, the next step's
    // first half kick once its length is chosen (below), both from one pass.
    second_half = second_half_sums(m, state_, booked_, 0.5 * dt);
    book_work(second_half.at_velocity, -dt);
    kick(m, state_, 0.5 * dt);
    kick_machine(m, state_, 0.5 * dt);
    book_work(second_half.second_half_kick(0.5 * dt), 1.0);
    state_.energy.kinetic = kinetic_energy(m, state_);
  });
  timer_.time(Stage::History, [&] {
    if (contacts_) {
      contacts_->update_history(m, state_);
      state_.energy.dissipated_plastic = contacts_->plastic_work(m, state_);
    }
    update_joint_buckling(m, joint_results_, state_);
    // Damage and buckling lower joint stiffness at the rotation the joints have now: the
    // bending energy that frees is gone from the springs (physics.md §5, booked).
    state_.energy.dissipated_fracture += bending_energy_released(m, joint_results_, state_);
  });
  choose_next_step();
  set_pending_work(second_half.next_first_half_kick(0.5 * dt, 0.5 * state_.time_step));
  const EnergyLedger& e = state_.energy;
  if (!std::isfinite(e.kinetic)) check_finite();
  // Energy blow-up: far more kinetic energy than was ever put in (physics.md §5 balance).
  const double supplied = std::abs(e.external_work) + std::abs(e.initial_total) + e.elastic();
  if (e.kinetic > 100.0 * supplied + 1e-9) {
    throw SimulationUnstable(
        state_.time, -1,
        fmt::format("simulation became unstable at t = {:.6g} s: kinetic energy {:.4g} J exceeds "
                    "100 times the energy supplied ({:.4g} J); time step {:.4g} s, stable limit "
                    "{:.4g} s",
                    state_.time, e.kinetic, supplied, state_.time_step, model_->time_step_limit));
  }
}

void Simulation::set_motions_running(bool running) {
  if (running == state_.motions_running) return;
  state_.motions_running = running;
  // The machine's velocities change now (held: 0); the forces of the next half kick are
  // those of the current positions, which a hold does not move.
}

void Simulation::check_finite() const {
  for (std::size_t i = 0; i < state_.position.size(); ++i) {
    if (!state_.position[i].allFinite() || !state_.velocity[i].allFinite() ||
        !state_.angular_momentum[i].allFinite()) {
      const int stem = model_->segments.stem[i];
      throw SimulationUnstable(
          state_.time, static_cast<int>(i),
          fmt::format("simulation became unstable at t = {:.6g} s: stem {} segment {} has a "
                      "non-finite position or velocity (time step {:.4g} s, stable limit {:.4g} s)",
                      state_.time, stem, model_->segments.index_in_stem[i], state_.time_step,
                      model_->time_step_limit));
    }
  }
  throw SimulationUnstable(state_.time, -1,
                           fmt::format("simulation became unstable at t = {:.6g} s: kinetic "
                                       "energy is not finite",
                                       state_.time));
}

}  // namespace stemsim
