#pragma once
// One simulation: a Model, its State, and the step function.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact_stage/contact_stage.hpp"
#include "model/booked_forces.hpp"
#include "model/model.hpp"
#include "model/simulation_unstable.hpp"
#include "model/stage_timer.hpp"
#include "model/state.hpp"
#include "sim/joint_forces.hpp"
#include "sim/work_booking.hpp"

namespace stemsim {

/// Everything a simulation carries from one step to the next (checkpoints, src/checkpoint).
struct SimulationSnapshot {
  State state;
  ContactHistory contacts;
};

class Simulation {
 public:
  /// A run from `initial`: forces and energies are evaluated at its time.
  Simulation(std::shared_ptr<const Model> model, State initial);
  /// Same, with the stem-pair friction springs of `carried` kept where those pairs touch
  /// (`--from`: a bed's stems and history under another scenario's machine).
  Simulation(std::shared_ptr<const Model> model, State initial, const ContactHistory& carried);
  /// A run continued from a snapshot of one with the same model: the next step() is the one
  /// the original run took next, bit for bit (no force evaluation here: the snapshot's forces
  /// are those of its last step).
  Simulation(std::shared_ptr<const Model> model, SimulationSnapshot snapshot);
  /// A run continued with stems appended to the model of `snapshot` (a baler's charge,
  /// src/feed): the old stems' state, springs and energy ledger carried on, the forces of now
  /// evaluated (no step is taken, nothing is integrated).
  struct Grown {};
  Simulation(std::shared_ptr<const Model> model, SimulationSnapshot snapshot, Grown);
  ~Simulation();

  /// Advances one time step (velocity Verlet):
  /// kick-drift (stems and load-driven joints), machine, broadphase, narrowphase, joints, body
  /// forces, load-driven joint forces, kick, history.
  void step();

  /// Runs or holds the machine motions from the next step on (phases: State::motion_time).
  void set_motions_running(bool running);
  /// Global damping (1/s) added to the model's from the next step on (phases).
  void set_phase_damping(double c) { state_.phase_damping = c; }

  const Model& model() const { return *model_; }
  const State& state() const { return state_; }
  /// The state and contact history now, for a checkpoint.
  SimulationSnapshot snapshot() const;
  const StageTimer& timer() const { return timer_; }
  StageTimer& timer() { return timer_; }
  /// Load cells of the moving machine links from the last step.
  const std::vector<LinkLoad>& link_loads() const;
  /// Joint results of the last step (moments, energies).
  const std::vector<JointResult>& joint_results() const { return joint_results_; }
  /// Plastic work (J) so far, from the laws' curves and the history.
  double plastic_work() const;
  /// The same from the contact forces (J): absorbed work less stored energy (a cross-check).
  double plastic_work_from_forces() const;
  /// World poses of the machine links (empty without a machine).
  const std::vector<Eigen::Isometry3d>& link_poses() const;
  /// Residual deformation d_p (m) of a history station.
  double residual_deformation(int station) const;

 private:
  /// All force stages at the current positions; returns the power bookkeeping.
  void compute_forces(double dt_for_energy);
  /// Forces at t of the initial state and the initial energy.
  void start();
  /// state_.time_step for the next step: the model's, or the adaptive one (sim/adaptive_step).
  void choose_next_step();
  void check_finite() const;

  std::shared_ptr<const Model> model_;
  State state_;
  StageTimer timer_;
  std::unique_ptr<ContactStage> contacts_;
  std::vector<JointResult> joint_results_;
  // The damping, friction and external forces per segment of the last force evaluation, whose
  // work the kicks book (sim/work_booking.hpp).
  BookedForces booked_;
  /// Adds `factor` times the categories' work on the segments to the ledger (dissipated =
  /// minus the damping's and the friction's work, external = the loads').
  void book_work(const CategoryWork& w, double factor);
  /// The next first half kick's work with the forces of now, into the ledger's pending fields.
  void set_pending_work();
  void set_pending_work(const CategoryWork& w);
  /// Books the pending work (the first half kick has been made).
  void book_pending_work();
};

}  // namespace stemsim
