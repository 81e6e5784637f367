#pragma once
// A checkpoint: the whole state of a run at one step, enough to continue it bit-identically
// (`stemsim run S.yaml --resume FILE`) or to start another scenario from its stems (`--from`).
//
// File layout (`<out>/checkpoints/checkpoint-NNNNNN.ckpt`, written atomically):
//   "STEMSIM-CHECKPOINT\n", u32 format version, u64 n, n bytes of JSON header (readable with
//   `head -c 2000`), then binary sections (tagged, little-endian, doubles byte for byte), then
//   a u64 FNV-1a hash of the binary part.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/records.hpp"
#include "scenario/scenario.hpp"
#include "sim/simulation.hpp"

namespace stemsim {

/// What a checkpoint is of: refusals compare these (checkpoint_refusal.hpp).
struct CheckpointHeader {
  std::string version;        // stemsim version that wrote it
  std::string scenario_name;
  std::string scenario_file;
  std::string scenario_hash;  // Scenario::content_hash
  std::string stems_hash;     // stems_fingerprint(model): the stems' make-up, for --from
  std::string machine_hash;   // machine_fingerprint(model): the link meshes as loaded
  std::int64_t segments = 0, stems = 0, joints = 0, stations_per_segment = 0;
  std::int64_t machine_joints = 0;  // entries of State::machine_position
  double time = 0.0;                // s
  std::int64_t step = 0;
};

/// The run driver's own state, versioned so that later drivers (phases) can add to it: a
/// reader takes any `version` up to its own and fills what an older one did not write.
struct RunDriverState {
  static constexpr int kVersion = 1;
  int version = kVersion;
  int phase_index = 0;            // index into the scenario's phases (0 without phases)
  double phase_start_time = 0.0;  // s, when that phase began
  nlohmann::json extra = nlohmann::json::object();  // further driver fields, by name
};

/// Where the outputs of the run stood.
struct RunProgress {
  double next_record = 0.0;      // s
  double next_checkpoint = 0.0;  // s
  std::int64_t checkpoints_written = 0;
  std::vector<std::string> link_names;  // sensors.csv links
  std::vector<SensorSample> samples;    // sensors.csv so far
  std::vector<std::pair<double, std::string>> vtk_stems, vtk_links;  // VTK frames so far
  std::vector<Vec3> probe_start;        // m, probe positions at the start of the run
  double wall_seconds = 0.0;            // s, wall time of the run so far (informative)
  RunDriverState driver;
};

struct Checkpoint {
  CheckpointHeader header;
  SimulationSnapshot simulation;
  RunProgress run;
};

/// Hash of the stems' make-up: per segment its stem, index, half length, radius and wall,
/// per stem its material and group, and the stations per segment (not masses: a bed settled at
/// one mass scaling may be pressed at another).
std::string stems_fingerprint(const Model& model);

/// Hash of the machine's link meshes as loaded (link frame vertices and triangles, scale
/// applied): the mesh files the URDF names, which the scenario's content hash does not read.
std::string machine_fingerprint(const Model& model);

/// The header for a checkpoint of `sc` at `state`.
CheckpointHeader make_checkpoint_header(const Scenario& sc, const Model& model, const State& state);

/// Writes atomically (temp file, then rename); throws std::runtime_error naming the path.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

/// Reads a checkpoint; a missing, foreign, corrupt or truncated file throws InputError naming
/// the file and what is wrong.
Checkpoint read_checkpoint(const std::filesystem::path& path);

/// Only the header (fast: stops after it).
CheckpointHeader read_checkpoint_header(const std::filesystem::path& path);

}  // namespace stemsim
