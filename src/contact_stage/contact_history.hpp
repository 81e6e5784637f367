#pragma once
// What the contact stage carries from one step to the next besides the State, so a checkpoint
// (src/checkpoint) can hold it and a resumed run continues bit-identically: the friction
// springs of the pair list, the positions that list was built from (the same positions give
// the same list, in the same order), the energies of the elastic balance and the plastic-work
// ledger's total.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/vec.hpp"

namespace stemsim {

struct ContactHistory {
  bool built = false;  // the stage has computed at least once (a pair list exists)
  // At the last pair-list rebuild: segment centres (m, world), orientations, link poses.
  std::vector<Vec3> rebuild_position;
  std::vector<Quat> rebuild_orientation;
  std::vector<Eigen::Isometry3d> rebuild_link_poses;
  // Per contact of the list: its key (segment a << 32 | partner segment, or 0x80000000 | link)
  // and the Cundall–Strack spring force it carries (N, world).
  std::vector<std::uint64_t> spring_keys;
  std::vector<Vec3> springs;
  double absorbed_elastic_work = 0.0;   // J
  double stored_elastic_energy = 0.0;   // J, at the last compute
  double initial_elastic_energy = 0.0;  // J, at the first compute
  double plastic_work = 0.0;            // J, PlasticWorkLedger total so far
  // The stems' load on each machine link at the last compute (force N, torque N m about the
  // link origin) and the links' poses then: the machine's work over the next step is booked
  // from them (ContactPower::machine_work). Empty before the first compute.
  std::vector<Vec3> link_forces, link_torques;
  std::vector<Eigen::Isometry3d> link_poses;

  /// Whether a key names a contact between two stem segments (not a machine link).
  static bool is_stem_pair(std::uint64_t key) { return (key & 0x80000000u) == 0; }
};

}  // namespace stemsim
