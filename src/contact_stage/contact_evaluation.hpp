#pragma once
// One contact's forces from its axis quadrature (physics.md §2-3): the normal law per point
// (plastic line law with history and stem-stem series split, or a point law on the largest
// overlap), damping from restitution on the tangent stiffness, never attractive, and
// Werner–Haff friction at the force centroid.
#include <array>
#include <cstdint>
#include <vector>

#include "contact_stage/axis_quadrature.hpp"
#include "contact_stage/contact_matrix.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// Kinematics of the partner body: a segment or a machine link.
struct PartnerMotion {
  Vec3 reference = Vec3::Zero();  // m: the segment centre, or the link origin
  Vec3 velocity = Vec3::Zero();   // m/s of the reference point
  Vec3 angular_velocity = Vec3::Zero();  // rad/s
  double mass = 0.0;              // kg; 0 = infinitely heavy (machine link)
  Vec3 point_velocity(const Vec3& p) const { return velocity + angular_velocity.cross(p - reference); }
};

/// A deformation reached at a history station this step.
struct HistoryCandidate {
  int station = -1;
  double deformation = 0.0;       // m, this stem's own part
  double crack_deformation = 0.0; // m, of the law that produced it
  std::int16_t partner = -1;      // partner index of the law (for d_p output)
  std::uint8_t support = 0;       // 1: a node just past a run end (interpolation support only)
};

/// One side of a quadrature point as the plastic law saw it this step, for the plastic-work
/// ledger (PlasticWorkLedger::add_points): the law, where the point reads its history, the
/// deformation the side took and the history it read (D0).
struct PlasticPoint {
  const PlasticLaw* law = nullptr;
  HistoryAt at;
  double deformation = 0.0;  // m, this side's part of the point's overlap
  double d_max = 0.0;        // m, the history the law read, at.d_max(state) before the step's raise
  double length = 0.0;       // m of axis: the point's weight times the side's share of it
  std::int32_t block = 0;    // the contact's power block (deterministic sums)
  bool damaged = false;      // the damage flag the law read
};

/// What a contact writes into the plastic history: the node candidates and the points' states.
struct HistoryWrites {
  std::vector<HistoryCandidate> candidates;
  std::vector<PlasticPoint> points;
  void clear() {
    candidates.clear();
    points.clear();
  }
};

struct ContactResult {
  bool active = false;
  bool force_free = false;  // active, but every force and torque below is zero
  Vec3 force_a = Vec3::Zero(), torque_a = Vec3::Zero();  // on a, about its centre
  Vec3 force_b = Vec3::Zero(), torque_b = Vec3::Zero();  // on the partner, about its reference
  double elastic_energy = 0.0;   // J stored
  double elastic_power = 0.0;    // W absorbed by the elastic normal force (plastic work rate + dE)
  double damping_power = 0.0;    // W dissipated (>= 0)
  double friction_power = 0.0;   // W, work rate of friction on the relative motion (spring
                                 // friction: its storage rate plus the dissipation)
  double tangential_energy = 0.0;  // J stored in the tangential spring
  double stiffness = 0.0;  // N/m, the stiffest of the normal tangent and the tangential spring
  // The normal damping's and the friction's shares of the forces above (on a, the partner's is
  // minus; torques on a and on the partner), whose work the energy ledger books
  // (sim/work_booking.hpp).
  Vec3 damping_force_a = Vec3::Zero(), damping_torque_a = Vec3::Zero(), damping_torque_b = Vec3::Zero();
  Vec3 friction_force_a = Vec3::Zero(), friction_torque_a = Vec3::Zero(), friction_torque_b = Vec3::Zero();
};

struct ContactLaws {
  const PairLaw* a = nullptr;  // law of segment a's stem against the partner
  const PairLaw* b = nullptr;  // stem pairs: law of b's stem against a's material
  int partner_of_a = -1;       // partner index a meets (b's material or the link material)
  int partner_of_b = -1;
};

/// The laws of stem segments a and b in contact: each one's stem against the other's material.
ContactLaws stem_pair_laws(const Model& model, const ContactMatrix& matrix, int a, int b);
/// The law of stem segment a against machine link `link` (its material in model.machine).
ContactLaws link_laws(const Model& model, const ContactMatrix& matrix, int a, int link);

/// Evaluates the contact of segment a with its partner from the quadrature points.
/// `dt` (s): the step the tangential spring is stretched over (0 at the initial evaluation);
/// `spring` (N, world): the contact's carried Cundall–Strack force, updated in place and zeroed
/// when the contact carries no normal force (null: no spring friction). Line laws append the
/// deformation history nodes reach to `history.candidates` and every point side's state to
/// `history.points` (with block 0: the caller tags them).
void evaluate_contact(const Model& model, const State& state, int a, const PartnerMotion& partner,
                      const ContactLaws& laws, const AxisQuadrature& q, double dt, Vec3* spring,
                      ContactResult& out, HistoryWrites& history);

/// Raises d_max (and its partner) and the damage flag of each station with the candidates.
/// The result does not depend on the order of the candidates (largest deformation wins, ties
/// go to the smaller partner index), so per-thread buffers can be applied in any order. A
/// support candidate (the continuation of a run's profile past its end) raises only a station
/// that no contact's own run reaches this step: where one does (a run cut at a joint, the
/// neighbour segment's run goes on), that run's own value is the location's deformation.
void apply_history(const std::vector<HistoryCandidate>& history, State& state);
/// The same over several candidate lists, for the stations in [first_station, last_station)
/// only (threads taking disjoint ranges of stations give the result of one call over all).
/// `reached` is scratch, sized to the stations by the caller (threads share it: each writes
/// only its range).
void apply_history(const std::vector<const std::vector<HistoryCandidate>*>& lists, State& state,
                   int first_station, int last_station, std::vector<std::uint8_t>& reached);

}  // namespace stemsim
