#pragma once
// The contact part of the step: broadphase, exact narrowphase, normal and friction forces,
// load cells and plastic history (physics.md §2-4). Implemented in contact_stage.cpp.
#include <memory>
#include <string>
#include <vector>

#include "contact_stage/contact_history.hpp"
#include "model/booked_forces.hpp"
#include "model/model.hpp"
#include "model/stage_timer.hpp"
#include "model/state.hpp"

namespace stemsim {

/// Force and torque the stems exert on one moving machine link (a load cell), world frame.
struct LinkLoad {
  Vec3 force = Vec3::Zero();   // N
  Vec3 torque = Vec3::Zero();  // N m about the link origin
};

/// Powers and energies of the contact forces this step.
struct ContactPower {
  // J, the machine links' work on the stems over the step just made (0 at dt = 0): minus the
  // stems' load on each link, trapezoid over the step, times the link's own displacement and
  // turn, -(F_n + F_n+1)/2 . (o_n+1 - o_n) - (T_n + T_n+1)/2 . theta (T about the link origin
  // o, theta the rotation vector of R_n+1 R_n^T). The displacement is the motion's own, so a
  // step across a stroke reversal or a hold books what the link did (the power at the step's
  // end velocity, as before 2026-12-18, booked a link's whole step at that velocity).
  double machine_work = 0.0;
  double elastic_absorbed = 0.0;  // W, work rate absorbed by the elastic normal forces
  double damping = 0.0;   // W, dissipated by contact damping (>= 0)
  double friction = 0.0;  // W, work rate of friction on the relative motion
  double tangential_energy = 0.0;  // J stored in the contacts' tangential springs now
  double elastic_energy = 0.0;  // J, recoverable energy stored in the contacts now
  int contact_count = 0;
};

class ContactStage {
 public:
  virtual ~ContactStage() = default;
  /// Adds contact forces to state.force/torque at the current positions and velocities;
  /// `dt` (s) is the step the powers are integrated over (0 at the initial evaluation).
  /// `booked` (optional): adds the normal damping's and the friction's shares per segment.
  virtual ContactPower compute(const Model& model, State& state, StageTimer& timer, double dt,
                               BookedForces* booked = nullptr) = 0;
  /// Raises the plastic history (d_max, damage) with the deformations of the last compute().
  virtual void update_history(const Model& model, State& state) = 0;
  /// Plastic work dissipated so far (J), from the laws' curves and the history
  /// (PlasticWorkField), not from the contact forces.
  virtual double plastic_work(const Model& model, const State& state) const = 0;
  /// The same from the contact forces: the work the elastic normal forces absorbed less what
  /// they store now (J). Differs from plastic_work() by the discretisation (and by a law whose
  /// forces disagree with its curves).
  virtual double plastic_work_from_forces() const = 0;
  /// Load cell per moving machine link (MachineModel::moving_links order), last compute().
  virtual const std::vector<LinkLoad>& link_loads() const = 0;
  /// World pose of every machine link at the last compute() (empty without a machine).
  virtual const std::vector<Eigen::Isometry3d>& link_poses() const = 0;
  /// Residual deformation d_p (m) of a history station.
  virtual double residual_deformation(const Model& model, const State& state,
                                      int station) const = 0;
  /// Adaptive steps (Model::adaptive_time_step): per segment, the sum over the contacts acting
  /// on it at the last compute() of their stiffness (ContactResult::stiffness) times both
  /// bodies' contact mobility (StepBounds::mobility; a machine part's is 0), 1/s^2. Empty
  /// for a fixed step.
  virtual const std::vector<double>& contact_lambda() const = 0;

  /// Checkpoints: the history the stage carries across steps (ContactHistory).
  virtual ContactHistory history() const = 0;
  /// A fresh stage made to continue from `history` at `state` (its pair list rebuilt from the
  /// saved positions, its springs and energies set), as if it had run to there. Throws
  /// std::runtime_error when the rebuilt list does not match the saved one.
  virtual void restore(const Model& model, State& state, const ContactHistory& history) = 0;
  /// A fresh stage that carries the stem-pair springs of `history` (by key) into its first
  /// pair list (`--from`: a bed's friction history under another machine).
  virtual void carry_stem_springs(const ContactHistory& history) = 0;
  /// A fresh stage for a model that is the history's model with stems appended (a baler's
  /// charge, src/feed): every spring by key (stem pairs and machine links), the elastic
  /// balance and the plastic-work total carried on; its first compute() builds a new list.
  virtual void carry_grown(const ContactHistory& history) = 0;
};

/// The stage for a model (null when the model has neither contacts nor machine).
std::unique_ptr<ContactStage> make_contact_stage(const Model& model);

}  // namespace stemsim
