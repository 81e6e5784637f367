#pragma once
// One simulation: a Model, its State, and the step function.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact_stage/contact_stage.hpp"
#include "model/simulation_unstable.hpp"
#include "sim/joint_forces.hpp"
#include "model/model.hpp"
#include "model/stage_timer.hpp"
#include "model/state.hpp"

namespace stemsim {

class Simulation {
 public:
  Simulation(std::shared_ptr<const Model> model, State initial);
  ~Simulation();

  /// Advances one time step (velocity Verlet):
  /// kick-drift, machine, broadphase, narrowphase, joints, body forces, kick, history.
  void step();

  /// Runs or holds the machine motions from the next step on (phases: State::motion_time).
  void set_motions_running(bool running);
  /// Global damping (1/s) added to the model's from the next step on (phases).
  void set_phase_damping(double c) { state_.phase_damping = c; }

  const Model& model() const { return *model_; }
  const State& state() const { return state_; }
  const StageTimer& timer() const { return timer_; }
  StageTimer& timer() { return timer_; }
  /// Load cells of the moving machine links from the last step.
  const std::vector<LinkLoad>& link_loads() const;
  /// Joint results of the last step (moments, energies).
  const std::vector<JointResult>& joint_results() const { return joint_results_; }
  /// Plastic work (J) so far.
  double plastic_work() const;
  /// World poses of the machine links (empty without a machine).
  const std::vector<Eigen::Isometry3d>& link_poses() const;
  /// Residual deformation d_p (m) of a history station.
  double residual_deformation(int station) const;

 private:
  /// All force stages at the current positions; returns the power bookkeeping.
  void compute_forces(double dt_for_energy);
  void check_finite() const;

  std::shared_ptr<const Model> model_;
  State state_;
  StageTimer timer_;
  std::unique_ptr<ContactStage> contacts_;
  std::vector<JointResult> joint_results_;
};

}  // namespace stemsim
