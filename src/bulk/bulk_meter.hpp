#pragma once
// Bulk density and pressure ahead of a pressing link (interface.md "Bulk, baler and restart"):
//   density  = m_ahead / (area (height_at_zero - travel))      kg/m^3
//   pressure = -F . n / area                                    Pa
// n = unit chamber direction (from the link into the chamber: along or against the joint axis,
// whichever side the stems lie on at the start), travel = q (a . n) the joint position q
// along n, m_ahead = the true (unscaled) mass of the segments whose centre lies ahead of the
// link frame's origin (its pressing face) along n, F = force of the stems on the link.
#include <Eigen/Geometry>
#include <vector>

#include "model/model.hpp"
#include "model/state.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

struct BulkReading {
  double density = 0.0;     // kg/m^3
  double pressure = 0.0;    // Pa, > 0 when the stems push the link back
  double travel = 0.0;      // m, into the chamber
  double mass_ahead = 0.0;  // kg, unscaled
  double mass_total = 0.0;  // kg, unscaled, all stems
  int stems_behind = 0;     // stems with a segment centre behind the link (left the chamber)
};

class BulkMeter {
 public:
  /// Resolves `spec.link` among the model's moving links (InputError at the bulk block's
  /// `link` key otherwise) and the chamber side from the stems' centre of mass at `state`.
  BulkMeter(const BulkSpec& spec, const Model& model, const State& state,
            const std::vector<Eigen::Isometry3d>& link_poses);

  /// Index of the link in the model's moving links (sensors.csv order).
  std::size_t moving_index() const { return moving_index_; }

  /// The unit chamber direction n (from the link into the chamber, world frame) at `link_poses`.
  Vec3 chamber_direction(const Model& model, const std::vector<Eigen::Isometry3d>& link_poses) const {
    return side_ * joint_axis_world(model, link_poses);
  }
  /// The link's index in the machine description.
  int link() const { return link_; }

  /// `link_force` (N, world frame): the stems' force on the link; `link_poses` at `state`.
  BulkReading read(const Model& model, const State& state,
                   const std::vector<Eigen::Isometry3d>& link_poses, const Vec3& link_force) const;

 private:
  Vec3 joint_axis_world(const Model& model, const std::vector<Eigen::Isometry3d>& poses) const;

  BulkSpec spec_;
  int link_ = -1, joint_ = -1;
  std::size_t moving_index_ = 0;
  double side_ = -1.0;  // chamber direction n = side_ * joint axis
};

}  // namespace stemsim
