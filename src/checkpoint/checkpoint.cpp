#include "checkpoint/checkpoint.hpp"

#include <fmt/format.h>

#include "checkpoint/binary_stream.hpp"
#include "core/atomic_file.hpp"
#include "core/content_hash.hpp"
#include "core/input_error.hpp"
#include "core/read_whole_file.hpp"
#include "model/machine_model.hpp"

namespace stemsim {

namespace {

constexpr std::string_view kMagic = "STEMSIM-CHECKPOINT\n";
constexpr std::uint32_t kFormatVersion = 8;  // 2: motion clock, phase damping, extra columns;
                                             // 3: load-driven joint forces; 4: the step
                                             // length and its extremes (adaptive steps);
                                             // 5: the VTK links frames one entry per link
                                             // (and the joints' across-axis spring);
                                             // 6: the friction springs' stored energy;
                                             // 7: the works pending for the next half kick;
                                             // 8: the links' loads and poses of the last compute

nlohmann::json header_json(const CheckpointHeader& h) {
  return {{"stemsim_version", h.version},   {"scenario", h.scenario_name},
          {"scenario_file", h.scenario_file}, {"scenario_hash", h.scenario_hash},
          {"stems_hash", h.stems_hash},     {"machine_hash", h.machine_hash},
          {"segments", h.segments},
          {"stems", h.stems},               {"joints", h.joints},
          {"stations_per_segment", h.stations_per_segment},
          {"machine_joints", h.machine_joints},
          {"time", h.time},                 {"step", h.step}};
}

CheckpointHeader header_from_json(const nlohmann::json& j) {
  CheckpointHeader h;
  h.version = j.at("stemsim_version").get<std::string>();
  h.scenario_name = j.at("scenario").get<std::string>();
  h.scenario_file = j.at("scenario_file").get<std::string>();
  h.scenario_hash = j.at("scenario_hash").get<std::string>();
  h.stems_hash = j.at("stems_hash").get<std::string>();
  h.machine_hash = j.at("machine_hash").get<std::string>();
  h.segments = j.at("segments").get<std::int64_t>();
  h.stems = j.at("stems").get<std::int64_t>();
  h.joints = j.at("joints").get<std::int64_t>();
  h.stations_per_segment = j.at("stations_per_segment").get<std::int64_t>();
  h.machine_joints = j.at("machine_joints").get<std::int64_t>();
  h.time = j.at("time").get<double>();
  h.step = j.at("step").get<std::int64_t>();
  return h;
}

void put_state(BinaryWriter& w, const State& s) {
  w.tag("STAT");
  w.put(s.time);
  w.put(s.step);
  w.put(s.position);
  w.put(s.orientation);
  w.put(s.velocity);
  w.put(s.angular_momentum);
  w.put(s.angular_velocity);
  w.put(s.force);
  w.put(s.torque);
  w.tag("HIST");
  w.put(s.d_max);
  w.put(s.damaged);
  w.put(s.d_max_partner);
  w.put(s.joint_buckled);
  w.tag("MACH");
  w.put(s.machine_position);
  w.put(s.machine_velocity);
  w.put(s.machine_force);
  w.put(s.motion_time);
  w.put<std::uint8_t>(s.motions_running ? 1 : 0);
  w.put(s.phase_damping);
  w.tag("STEP");
  for (const double v : {s.time_step, s.stable_limit_now, s.shortest_step, s.longest_step}) w.put(v);
  w.tag("ENER");
  const EnergyLedger& e = s.energy;
  for (const double v : {e.kinetic, e.elastic_joints, e.elastic_contacts, e.elastic_friction,
                         e.dissipated_damping, e.friction_work,
                         e.dissipated_plastic, e.dissipated_fracture, e.external_work,
                         e.initial_total, e.pending_damping, e.pending_friction, e.pending_external})
    w.put(v);
}

void get_state(BinaryReader& r, State& s) {
  r.tag("STAT");
  r.get(s.time);
  s.step = r.get<std::int64_t>();
  r.get(s.position);
  r.get(s.orientation);
  r.get(s.velocity);
  r.get(s.angular_momentum);
  r.get(s.angular_velocity);
  r.get(s.force);
  r.get(s.torque);
  r.tag("HIST");
  r.get(s.d_max);
  r.get(s.damaged);
  r.get(s.d_max_partner);
  r.get(s.joint_buckled);
  r.tag("MACH");
  r.get(s.machine_position);
  r.get(s.machine_velocity);
  r.get(s.machine_force);
  r.get(s.motion_time);
  s.motions_running = r.get<std::uint8_t>() != 0;
  r.get(s.phase_damping);
  r.tag("STEP");
  for (double* v : {&s.time_step, &s.stable_limit_now, &s.shortest_step, &s.longest_step}) r.get(*v);
  r.tag("ENER");
  EnergyLedger& e = s.energy;
  for (double* v : {&e.kinetic, &e.elastic_joints, &e.elastic_contacts, &e.elastic_friction,
                    &e.dissipated_damping, &e.friction_work,
                    &e.dissipated_plastic, &e.dissipated_fracture, &e.external_work,
                    &e.initial_total, &e.pending_damping, &e.pending_friction, &e.pending_external})
    r.get(*v);
}

void put_contacts(BinaryWriter& w, const ContactHistory& c) {
  w.tag("CONT");
  w.put<std::uint8_t>(c.built ? 1 : 0);
  w.put(c.rebuild_position);
  w.put(c.rebuild_orientation);
  w.put(c.rebuild_link_poses);
  w.put(c.spring_keys);
  w.put(c.springs);
  w.put(c.absorbed_elastic_work);
  w.put(c.stored_elastic_energy);
  w.put(c.initial_elastic_energy);
  w.put(c.plastic_work);
  w.put(c.link_forces);
  w.put(c.link_torques);
  w.put(c.link_poses);
}

void get_contacts(BinaryReader& r, ContactHistory& c) {
  r.tag("CONT");
  c.built = r.get<std::uint8_t>() != 0;
  r.get(c.rebuild_position);
  r.get(c.rebuild_orientation);
  r.get(c.rebuild_link_poses);
  r.get(c.spring_keys);
  r.get(c.springs);
  r.get(c.absorbed_elastic_work);
  r.get(c.stored_elastic_energy);
  r.get(c.initial_elastic_energy);
  r.get(c.plastic_work);
  r.get(c.link_forces);
  r.get(c.link_torques);
  r.get(c.link_poses);
}

void put_frames(BinaryWriter& w, const std::vector<std::pair<double, std::string>>& frames) {
  w.put<std::uint64_t>(frames.size());
  for (const auto& [t, name] : frames) {
    w.put(t);
    w.put(name);
  }
}

void get_frames(BinaryReader& r, std::vector<std::pair<double, std::string>>& frames) {
  frames.resize(r.get<std::uint64_t>());
  for (auto& [t, name] : frames) {
    r.get(t);
    r.get(name);
  }
}

void put_run(BinaryWriter& w, const RunProgress& p) {
  w.tag("RUNP");
  w.put(p.next_record);
  w.put(p.next_checkpoint);
  w.put(p.checkpoints_written);
  w.put(p.wall_seconds);
  w.tag("SENS");
  w.put(p.link_names);
  w.put<std::uint64_t>(p.samples.size());
  for (const SensorSample& s : p.samples) {
    w.put(s.time);
    w.put(s.position);
    w.put(s.force);
    w.put(s.torque);
    w.put(s.extra);
  }
  w.tag("VTKS");
  put_frames(w, p.vtk_stems);
  put_frames(w, p.vtk_links);
  w.tag("PROB");
  w.put(p.probe_start);
  // The driver's state as versioned JSON: a later driver adds fields without a new format.
  w.tag("DRIV");
  w.put(nlohmann::json{{"version", p.driver.version},
                       {"phase_index", p.driver.phase_index},
                       {"extra", p.driver.extra}}
            .dump());
  w.put(p.driver.phase_start_time);  // s, as raw bytes like every time
}

void get_run(BinaryReader& r, RunProgress& p) {
  r.tag("RUNP");
  r.get(p.next_record);
  r.get(p.next_checkpoint);
  p.checkpoints_written = r.get<std::int64_t>();
  r.get(p.wall_seconds);
  r.tag("SENS");
  r.get(p.link_names);
  p.samples.resize(r.get<std::uint64_t>());
  for (SensorSample& s : p.samples) {
    r.get(s.time);
    r.get(s.position);
    r.get(s.force);
    r.get(s.torque);
    r.get(s.extra);
  }
  r.tag("VTKS");
  get_frames(r, p.vtk_stems);
  get_frames(r, p.vtk_links);
  r.tag("PROB");
  r.get(p.probe_start);
  r.tag("DRIV");
  std::string text;
  r.get(text);
  const nlohmann::json j = nlohmann::json::parse(text);
  p.driver.version = j.value("version", 1);
  if (p.driver.version > RunDriverState::kVersion)
    throw CheckpointFormatError(fmt::format("run-driver state version {} is newer than this "
                                            "program's {}", p.driver.version, RunDriverState::kVersion));
  p.driver.phase_index = j.value("phase_index", 0);
  p.driver.extra = j.value("extra", nlohmann::json::object());
  r.get(p.driver.phase_start_time);
}

/// Splits a file into its header JSON and binary body; throws CheckpointFormatError.
std::pair<nlohmann::json, std::string_view> split(std::string_view bytes) {
  if (bytes.substr(0, kMagic.size()) != kMagic)
    throw CheckpointFormatError("not a stemsim checkpoint (no STEMSIM-CHECKPOINT mark)");
  BinaryReader r(bytes.substr(kMagic.size()));
  const auto format = r.get<std::uint32_t>();
  if (format != kFormatVersion)
    throw CheckpointFormatError(fmt::format("checkpoint format {} (this program reads format {})",
                                            format, kFormatVersion));
  std::string header;
  r.get(header);
  const std::size_t body_at = kMagic.size() + sizeof(std::uint32_t) + sizeof(std::uint64_t) + header.size();
  try {
    return {nlohmann::json::parse(header), bytes.substr(body_at)};
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointFormatError(std::string("unreadable header: ") + e.what());
  }
}

std::string read_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string(), 0, "", "an existing checkpoint file");
  return read_whole_file(path);
}

}  // namespace

std::string stems_fingerprint(const Model& m) {
  BinaryWriter w;
  w.put<std::int64_t>(m.stations_per_segment);
  w.put(m.segments.stem);
  w.put(m.segments.index_in_stem);
  w.put(m.segments.half_length);
  w.put(m.segments.radius);
  w.put(m.segments.wall);
  for (const StemInfo& s : m.stems) {
    w.put(s.first_segment);
    w.put(s.segment_count);
    w.put(s.material);
    w.put(s.group);
    w.put(s.length);
  }
  return ContentHash().add(w.bytes()).hex();
}

std::string machine_fingerprint(const Model& m) {
  if (!m.machine) return "none";
  BinaryWriter w;
  for (const auto& mesh : m.machine->link_mesh) {
    w.tag(mesh ? "MESH" : "NONE");
    if (!mesh) continue;
    w.put(mesh->vertices());
    w.put<std::uint64_t>(mesh->triangles().size());
    for (const auto& t : mesh->triangles())
      for (const int v : t) w.put(v);
  }
  return ContentHash().add(w.bytes()).hex();
}

CheckpointHeader make_checkpoint_header(const Scenario& sc, const Model& m, const State& s) {
  CheckpointHeader h;
  h.version = STEMSIM_VERSION;
  h.scenario_name = sc.name;
  h.scenario_file = sc.file;
  h.scenario_hash = sc.content_hash;
  h.stems_hash = stems_fingerprint(m);
  h.machine_hash = machine_fingerprint(m);
  h.segments = static_cast<std::int64_t>(m.segments.size());
  h.stems = static_cast<std::int64_t>(m.stems.size());
  h.joints = static_cast<std::int64_t>(m.joints.size());
  h.stations_per_segment = m.stations_per_segment;
  h.machine_joints = static_cast<std::int64_t>(s.machine_position.size());
  h.time = s.time;
  h.step = s.step;
  return h;
}

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  BinaryWriter body;
  put_state(body, c.simulation.state);
  put_contacts(body, c.simulation.contacts);
  put_run(body, c.run);
  body.tag("END.");
  BinaryWriter file;
  file.put<std::uint32_t>(kFormatVersion);
  file.put(header_json(c.header).dump(1));
  std::string out(kMagic);
  out += file.bytes();
  out += body.bytes();
  BinaryWriter sum;
  sum.put(ContentHash().add(body.bytes()).value());
  out += sum.bytes();
  write_file_atomically(path, out);
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  const std::string bytes = read_bytes(path);
  try {
    const auto [header, rest] = split(bytes);
    if (rest.size() < sizeof(std::uint64_t)) throw CheckpointFormatError("the file ends early (truncated)");
    const std::string_view body = rest.substr(0, rest.size() - sizeof(std::uint64_t));
    std::uint64_t sum = 0;
    std::memcpy(&sum, rest.data() + body.size(), sizeof sum);
    if (sum != ContentHash().add(body).value())
      throw CheckpointFormatError("its content hash does not match (corrupt or truncated)");
    Checkpoint c;
    c.header = header_from_json(header);
    BinaryReader r(body);
    get_state(r, c.simulation.state);
    get_contacts(r, c.simulation.contacts);
    get_run(r, c.run);
    r.tag("END.");
    return c;
  } catch (const CheckpointFormatError& e) {
    throw InputError(path.string(), 0, "", "a stemsim checkpoint", e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), 0, "", "a stemsim checkpoint", e.what());
  }
}

CheckpointHeader read_checkpoint_header(const std::filesystem::path& path) {
  const std::string bytes = read_bytes(path);
  try {
    return header_from_json(split(bytes).first);
  } catch (const CheckpointFormatError& e) {
    throw InputError(path.string(), 0, "", "a stemsim checkpoint", e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), 0, "", "a stemsim checkpoint", e.what());
  }
}

}  // namespace stemsim
