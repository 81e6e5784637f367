#include "checkpoint/checkpoint_refusal.hpp"

#include <fmt/format.h>

namespace stemsim {

namespace {

std::string version_refusal(const CheckpointHeader& saved) {
  if (saved.version == STEMSIM_VERSION) return "";
  return fmt::format("it was written by stemsim {}, this is stemsim {} (results would differ)",
                     saved.version, STEMSIM_VERSION);
}

std::string size_refusal(const CheckpointHeader& saved, const CheckpointHeader& now) {
  const auto differs = [](const char* what, std::int64_t a, std::int64_t b) {
    return fmt::format("its model has {} {}, this one {}", a, what, b);
  };
  if (saved.stems != now.stems) return differs("stems", saved.stems, now.stems);
  if (saved.segments != now.segments) return differs("segments", saved.segments, now.segments);
  if (saved.joints != now.joints) return differs("joints and supports", saved.joints, now.joints);
  if (saved.stations_per_segment != now.stations_per_segment)
    return differs("history stations per segment", saved.stations_per_segment, now.stations_per_segment);
  return "";
}

}  // namespace

std::string resume_refusal(const CheckpointHeader& saved, const CheckpointHeader& now) {
  if (auto why = version_refusal(saved); !why.empty()) return why;
  if (auto why = size_refusal(saved, now); !why.empty()) return why;
  if (saved.machine_joints != now.machine_joints)
    return fmt::format("its machine has {} joints, this one {}", saved.machine_joints, now.machine_joints);
  if (saved.scenario_hash != now.scenario_hash)
    return fmt::format("it is of scenario '{}' ({}) with content hash {}, this scenario '{}' ({}) "
                       "hashes to {}: the scenario, a --set value, a params file, the URDF or a "
                       "motion table changed (use --from to start another scenario from its stems)",
                       saved.scenario_name, saved.scenario_file, saved.scenario_hash,
                       now.scenario_name, now.scenario_file, now.scenario_hash);
  if (saved.machine_hash != now.machine_hash)
    return fmt::format("its machine's meshes (fingerprint {}) differ from this scenario's ({}): a "
                       "mesh file the URDF names changed",
                       saved.machine_hash, now.machine_hash);
  return "";
}

std::string from_refusal(const CheckpointHeader& saved, const CheckpointHeader& now) {
  if (auto why = version_refusal(saved); !why.empty()) return why;
  if (auto why = size_refusal(saved, now); !why.empty()) return why;
  if (saved.stems_hash != now.stems_hash)
    return fmt::format("its stems (scenario '{}', fingerprint {}) differ from this scenario's "
                       "(fingerprint {}): lengths, diameters, walls, segments, materials or "
                       "groups are not the same",
                       saved.scenario_name, saved.stems_hash, now.stems_hash);
  return "";
}

}  // namespace stemsim
