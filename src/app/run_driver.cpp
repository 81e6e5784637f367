#include "app/run_driver.hpp"

#include <set>
#include <omp.h>

#include <cmath>
#include <fmt/format.h>

#include "app/energy_release_check.hpp"
#include "app/expectation_check.hpp"
#include "app/output_records.hpp"
#include "app/phased_run.hpp"
#include "app/progress.hpp"
#include "app/run_summary.hpp"
#include "app/stop_signal.hpp"
#include "app/thread_choice.hpp"
#include "checkpoint/checkpoint_refusal.hpp"
#include "core/input_error.hpp"
#include "output/stems_csv.hpp"
#include "output/summary_json.hpp"
#include "feed/grown_state.hpp"
#include "sim/model_builder.hpp"

namespace stemsim {

namespace {

namespace fs = std::filesystem;

/// The stems of `from` (positions, velocities, plastic history, buckled joints) in `state`,
/// whose machine and time stay those of the new scenario.
void take_stems(const State& from, State& state) {
  state.position = from.position;
  state.orientation = from.orientation;
  state.velocity = from.velocity;
  state.angular_momentum = from.angular_momentum;
  state.angular_velocity = from.angular_velocity;
  state.d_max = from.d_max;
  state.damaged = from.damaged;
  state.d_max_partner = from.d_max_partner;
  state.joint_buckled = from.joint_buckled;
}

/// The first State vector whose length differs between a checkpoint and the built model.
std::string state_size_refusal(const State& saved, const State& built) {
  const auto check = [](const char* what, std::size_t a, std::size_t b) {
    return a == b ? std::string() : fmt::format("its state has {} {}, this model {}", a, what, b);
  };
  for (const std::string& why :
       {check("positions", saved.position.size(), built.position.size()),
        check("orientations", saved.orientation.size(), built.orientation.size()),
        check("velocities", saved.velocity.size(), built.velocity.size()),
        check("angular momenta", saved.angular_momentum.size(), built.angular_momentum.size()),
        check("angular velocities", saved.angular_velocity.size(), built.angular_velocity.size()),
        check("forces", saved.force.size(), built.force.size()),
        check("torques", saved.torque.size(), built.torque.size()),
        check("history stations", saved.d_max.size(), built.d_max.size()),
        check("damage flags", saved.damaged.size(), built.damaged.size()),
        check("history partners", saved.d_max_partner.size(), built.d_max_partner.size()),
        check("joint flags", saved.joint_buckled.size(), built.joint_buckled.size())})
    if (!why.empty()) return why;
  return "";
}

Checkpoint read_fitting_checkpoint(const fs::path& file, const char* option,
                                   const CheckpointHeader& now, const State& built, bool resume) {
  Checkpoint c = read_checkpoint(file);
  std::string why = resume ? resume_refusal(c.header, now) : from_refusal(c.header, now);
  if (why.empty()) why = state_size_refusal(c.simulation.state, built);
  if (why.empty() && resume && c.simulation.state.machine_position.size() != built.machine_position.size())
    why = "its machine state differs in size from this scenario's";
  if (!why.empty()) {
    throw InputError(file.string(), 0, option,
                     resume ? "a checkpoint of this scenario" : "a checkpoint with the same stems",
                     "a checkpoint that does not fit: " + why);
  }
  return c;
}

/// A summary number (null where it was not finite).
double number_or_nan(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

}  // namespace

RunDriver::RunDriver(const Scenario& sc, const RunOptions& options) : sc_(sc), options_(options) {
  if (!options.resume.empty() && !options.from.empty())
    throw InputError("--resume", 0, "", "either --resume or --from, not both");
  if (options.threads > 0) omp_set_num_threads(options.threads);
  BuiltScenario built = build_scenario(sc);  // throws InputError before anything is written
  std::size_t segments = built.model->segments.size();
  if (sc.feed) {
    feed_.emplace(sc, *built.model);
    most_charges_ = feed_->charges_due(sc.simulation.motion_end(), 0.5 * built.model->time_step);
    segments += static_cast<std::size_t>(most_charges_) * sc.feed->count * sc.stems[sc.feed->group].segments;
    if (!options.resume.empty()) {
      // The model of the checkpoint: the charges it had been fed (their stems; the state
      // says where they are).
      const Checkpoint peek = read_checkpoint(options.resume);
      const int fed = peek.run.driver.extra.contains("feed")
                          ? peek.run.driver.extra.at("feed").at("charges").get<int>()
                          : 0;
      for (int n = 0; n < fed; ++n) charges_.push_back(charge_properties(sc, n));
      if (fed > 0) built = build_scenario(sc, charges_);
    }
  }
  thread_choice_ = choose_threads(options.threads, segments);
  omp_set_num_threads(thread_choice_.threads);
  threads_ = thread_choice_.threads;
  check_probes(sc, *built.model);
  // The first phase decides whether the machine moves and the damping from the first step.
  built.state.motions_running = PhasedRun::first_phase_runs(sc);
  built.state.phase_damping = PhasedRun::first_phase_damping(sc);
  const CheckpointHeader now = make_checkpoint_header(sc, *built.model, built.state);
  const double every = sc.output.checkpoint_every;
  if (!options.resume.empty()) {
    Checkpoint c = read_fitting_checkpoint(options.resume, "--resume", now, built.state, true);
    if (c.run.link_names != moving_link_names(*built.model))
      throw InputError(options.resume.string(), 0, "--resume", "the sensors of this scenario",
                       fmt::format("{} other links", c.run.link_names.size()));
    sim_ = std::make_unique<Simulation>(built.model, std::move(c.simulation));
    resumed_ = std::move(c.run);
    next_record_ = resumed_->next_record;
    next_checkpoint_ = every > 0.0 ? resumed_->next_checkpoint : 0.0;
    // A checkpoint_every changed since (it is not part of the scenario hash): the next one due.
    if (every > 0.0 && !(next_checkpoint_ > sim_->state().time))
      next_checkpoint_ = (std::floor(sim_->state().time / every) + 1.0) * every;
    checkpoints_written_ = resumed_->checkpoints_written;
    last_checkpoint_step_ = sim_->state().step;
    probe_start_ = resumed_->probe_start;
    driver_ = resumed_->driver;
    wall_before_ = resumed_->wall_seconds;
  } else if (!options.from.empty()) {
    const Checkpoint c = read_fitting_checkpoint(options.from, "--from", now, built.state, false);
    take_stems(c.simulation.state, built.state);
    sim_ = std::make_unique<Simulation>(built.model, std::move(built.state), c.simulation.contacts);
  } else {
    sim_ = std::make_unique<Simulation>(built.model, std::move(built.state));
  }
  if (feed_ && !resumed_) feed_due_charges();  // a crank that starts retracted: the first charge
  phased_ = std::make_unique<PhasedRun>(sc, *sim_);  // throws InputError for a bad bulk block
  if (resumed_ && driver_.extra.contains("phased")) phased_->restore(driver_.extra.at("phased"));
  if (feed_) {
    strokes_ = std::make_unique<StrokeLog>(*feed_, *sc.bulk);
    if (resumed_ && driver_.extra.contains("feed")) strokes_->restore(driver_.extra.at("feed").at("strokes"));
  }
  if (!resumed_) {
    probe_start_ = probe_positions(sc, *sim_);
    next_record_ = sim_->model().output_every;
    next_checkpoint_ = every;
  }
}

RunDriver::~RunDriver() = default;

void RunDriver::open_outputs(const std::optional<RunProgress>& resumed) {
  fs::create_directories(options_.out_dir);
  log_ = std::make_unique<SensorLog>(moving_link_names(sim_->model()), phased_->extra_columns());
  if (resumed)
    for (const SensorSample& s : resumed->samples) log_->add(s);
  // sensors.csv and the .pvd files are rewritten to what the checkpoint knew: rows and frames
  // a killed run wrote after it are replaced as the run gets there again.
  if (!log_->link_names().empty()) sensors_.emplace(options_.out_dir / "sensors.csv", *log_);
  if (sc_.output.vtk) {
    if (resumed) {
      copy_earlier_frames(*resumed);
      vtk_.emplace(options_.out_dir, resumed->vtk_stems, resumed->vtk_links);
    } else {
      vtk_.emplace(options_.out_dir);
    }
  }
}

void RunDriver::copy_earlier_frames(const RunProgress& resumed) const {
  // Resumed into another folder: the frames before the checkpoint are those of the run that
  // wrote it (<run>/checkpoints/<file> -> <run>/vtk/), copied so the .pvd names only files that
  // exist. A frame that cannot be found there is named in a warning.
  const fs::path from = fs::absolute(options_.resume).parent_path().parent_path() / "vtk";
  const fs::path to = options_.out_dir / "vtk";
  fs::create_directories(to);
  std::error_code ec;
  if (!fs::is_directory(from, ec) || fs::equivalent(from, to, ec)) return;
  int missing = 0;
  std::set<std::string> copied;  // a link that did not move names one file in many frames
  for (const auto* frames : {&resumed.vtk_stems, &resumed.vtk_links}) {
    for (const auto& [time, name] : *frames) {
      if (!copied.insert(name).second) continue;
      if (!fs::copy_file(from / name, to / name, fs::copy_options::overwrite_existing, ec)) ++missing;
    }
  }
  if (missing > 0)
    fmt::print(stderr, "warning: {} VTK frames before the checkpoint were not found in {}\n",
               missing, from.string());
}

void RunDriver::record() {
  sim_->timer().time(Stage::Output, [&] {
    if (!log_->link_names().empty()) {
      SensorSample s = sensor_sample(*sim_);
      s.extra = phased_->record(*sim_);
      if (strokes_) {
        const BulkMeter& meter = *phased_->bulk_meter();
        strokes_->sample(sim_->model(), sim_->state(), meter, sim_->link_poses(),
                         sim_->link_loads()[meter.moving_index()].force);
      }
      log_->add(s);
      sensors_->append(*log_, s);
    }
    if (vtk_) vtk_->write_frame(sim_->state().time, segment_records(*sim_), surface_records(*sim_));
  });
}

RunProgress RunDriver::progress() const {
  RunProgress p;
  p.next_record = next_record_;
  p.next_checkpoint = next_checkpoint_;
  p.checkpoints_written = checkpoints_written_;
  p.link_names = log_->link_names();
  p.samples = log_->samples();
  if (vtk_) {
    p.vtk_stems = vtk_->stems_frames();
    p.vtk_links = vtk_->links_frames();
  }
  p.probe_start = probe_start_;
  p.wall_seconds = wall_seconds();
  p.driver = driver_;
  p.driver.phase_index = static_cast<int>(phased_->phase_index());
  p.driver.extra["phased"] = phased_->save();
  if (strokes_)
    p.driver.extra["feed"] = {{"charges", static_cast<int>(charges_.size())}, {"strokes", strokes_->save()}};
  return p;
}

void RunDriver::write_checkpoint() {
  sim_->timer().time(Stage::Output, [&] {
    if (vtk_) vtk_->write_index();  // the series as the checkpoint knows it
    Checkpoint c;
    c.header = make_checkpoint_header(sc_, sim_->model(), sim_->state());
    c.simulation = sim_->snapshot();
    ++checkpoints_written_;
    c.run = progress();
    const fs::path dir = options_.out_dir / "checkpoints";
    fs::create_directories(dir);
    const fs::path file = dir / fmt::format("checkpoint-{:06d}.ckpt", checkpoints_written_);
    // The summary of the run so far, marked incomplete (a sweep does not take it as finished),
    // written before the checkpoint file: once a checkpoint exists, so does a summary of its
    // step (a run killed between the two leaves the previous checkpoint and a newer summary).
    nlohmann::json doc = summary_document(wall_seconds());
    doc["complete"] = false;
    write_summary(options_.out_dir / "summary.json", doc);
    stemsim::write_checkpoint(file, c);
    last_checkpoint_step_ = sim_->state().step;
    if (!options_.quiet)
      fmt::print("checkpoint: {} (t = {:.6g} s, step {})\n", file.string(), sim_->state().time,
                 sim_->state().step);
  });
}

double RunDriver::wall_seconds() const {
  return wall_before_ +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

nlohmann::json RunDriver::summary_document(double wall) const {
  Summary summary = make_summary(sc_, *sim_, *log_, wall, threads_);
  summary.extra["thread_choice"] = thread_choice_.reason;
  // The plastic work of energy.dissipated.plastic comes from the laws' curves; this one from
  // the contact forces (their difference: the discretisation of the history).
  summary.extra["plastic_work_from_forces"] = sim_->plastic_work_from_forces();
  std::vector<std::string> warnings = energy_release_warnings(sim_->model(), sim_->state());
  for (const std::string& w : phased_->warnings(sim_->model().mass_scaling)) warnings.push_back(w);
  if (!warnings.empty()) summary.extra["warnings"] = warnings;
  nlohmann::json doc = summary_to_json(summary);
  const nlohmann::json probes = probes_json(sc_, probe_start_, probe_positions(sc_, *sim_));
  if (!probes.empty()) doc["probes"] = probes;
  phased_->summarize(doc);
  if (strokes_) {
    doc["strokes"] = strokes_->summary();
    doc["feed"] = {{"charges", static_cast<int>(charges_.size())},
                   {"stems_per_charge", sc_.feed->count},
                   {"stems", static_cast<int>(sim_->model().stems.size())}};
    if (!feed_failure_.empty()) doc["feed"]["failure"] = feed_failure_;
  }
  return doc;
}

void RunDriver::feed_due_charges() {
  const double tolerance = 0.5 * sim_->state().time_step;
  while (static_cast<int>(charges_.size()) < feed_->charges_due(sim_->state().motion_time, tolerance)) {
    const Model& old = sim_->model();
    const State& now = sim_->state();
    const int n = static_cast<int>(charges_.size());
    charges_.push_back(draw_charge(sc_, n, segment_capsules(old, now)));
    BuiltScenario built = build_scenario(sc_, charges_);
    SimulationSnapshot snapshot = sim_->snapshot();
    snapshot.state = grow_state(old, now, *built.model, std::move(built.state));
    const StageTimer timer = sim_->timer();
    auto grown = std::make_unique<Simulation>(built.model, std::move(snapshot), Simulation::Grown{});
    grown->timer() = timer;
    sim_ = std::move(grown);
    if (!options_.quiet && sim_->state().time > 0.0)
      fmt::print("\rcharge {} arrived at t = {:.6g} s: {} stems{:20}\n", n + 1,
                 sim_->state().time, sim_->model().stems.size(), "");
  }
}

std::string RunDriver::progress_label() const {
  std::string label = phased_->progress_label();
  if (feed_) {
    const int stroke = feed_->stroke_at(sim_->state().motion_time);
    label += fmt::format("{}stroke {}/{}", label.empty() ? "" : " ", stroke, most_charges_);
  }
  return label;
}

void RunDriver::advance() {
  // Copies: a fed charge replaces the simulation and its model.
  const double output_every = sim_->model().output_every;
  const double every = sc_.output.checkpoint_every;
  ProgressLine progress(!options_.quiet, phased_->latest_end(), sim_->state().time,
                        sim_->state().step);
  const bool phases = !sc_.phases.empty();
  for (bool more = phased_->running(*sim_); more;) {
    sim_->step();
    const std::size_t phase = phased_->phase_index();
    more = phased_->after_step(*sim_);
    if (strokes_) {
      const BulkMeter& meter = *phased_->bulk_meter();
      strokes_->observe(sim_->model(), sim_->state(), meter, sim_->link_poses(),
                        sim_->link_loads()[meter.moving_index()].force);
      if (more) {
        try {
          feed_due_charges();
        } catch (const InputError& e) {
          feed_failure_ = e.what();
          more = false;
        }
      }
    }
    const double dt = sim_->state().time_step;  // the next step: a record at the nearest step
    if (sim_->state().time >= next_record_ - 0.5 * dt) {
      record();
      next_record_ += output_every;
    } else if (phases && (phase != phased_->phase_index() || !more)) {
      record();  // every phase's end is in the records
    }
    if (every > 0.0 && sim_->state().time >= next_checkpoint_ - 0.5 * dt) {
      next_checkpoint_ += every;
      write_checkpoint();
    }
    progress.update(sim_->state().time, sim_->state().step, progress_label(), phased_->latest_end());
    if ((stop_signal_ = StopSignals::received()) != 0) break;
  }
  progress.finish();
}

RunOutcome RunDriver::run() {
  const Model& m = sim_->model();
  if (!options_.quiet) {
    fmt::print("stemsim {}: scenario '{}', {} stems, {} segments, time step {} "
               "(stable limit {:.4g} s), {} thread(s) ({})\n",
               STEMSIM_VERSION, sc_.name, m.stems.size(), m.segments.size(),
               m.adaptive_time_step
                   ? fmt::format("adaptive, first {:.4g} s", sim_->state().time_step)
                   : fmt::format("{:.4g} s", m.time_step),
               m.time_step_limit, threads_, thread_choice_.reason);
    if (resumed_)
      fmt::print("resuming from {} at t = {:.6g} s (step {})\n", options_.resume.string(),
                 sim_->state().time, sim_->state().step);
    if (!options_.from.empty())
      fmt::print("stems from {}\n", options_.from.string());
  }
  StopSignals signals;
  start_ = std::chrono::steady_clock::now();
  open_outputs(resumed_);
  if (!resumed_) record();
  int exit_code = 0;
  std::string failure;
  try {
    advance();
  } catch (const SimulationUnstable& e) {
    exit_code = kExitUnstable;
    failure = e.what();
  }
  if (!feed_failure_.empty()) {
    exit_code = kExitBadInput;
    failure = feed_failure_;
  }
  if (exit_code == 0 && stop_signal_ != 0) exit_code = kExitStopped;
  return finish(exit_code, failure);
}

RunOutcome RunDriver::finish(int exit_code, const std::string& failure) {
  const Model& m = sim_->model();
  if (vtk_) vtk_->write_index();
  // A checkpoint at the end: to resume a stopped run, or to start others from this bed.
  const bool stopped = exit_code == kExitStopped;
  if (exit_code != kExitUnstable && (stopped || sc_.output.checkpoint_every > 0.0) &&
      last_checkpoint_step_ != sim_->state().step)
    write_checkpoint();
  const double wall = wall_seconds();
  nlohmann::json doc = summary_document(wall);
  if (exit_code == kExitUnstable) doc["extra"]["unstable"] = failure;
  doc["complete"] = !stopped;
  if (stopped) doc["stopped"] = stop_signal_ == SIGINT ? "SIGINT" : "SIGTERM";

  if (exit_code != kExitUnstable) write_stems_csv(options_.out_dir / "stems.csv", segment_records(*sim_));
  if (!log_->link_names().empty() && sc_.output.plots) {
    write_force_plots(options_.out_dir, *sim_, *log_);
    phased_->write_plots(options_.out_dir);
    if (strokes_) strokes_->write_plots(options_.out_dir);
  }
  bool all_passed = true;
  std::optional<InputError> expect_error;
  if (!stopped) {
    // Expectations are evaluated on the summary document and the sensors.csv written; a
    // metric or column that does not exist is bad input (exit 2) once summary.json is written.
    const ExpectationOutcome checked = check_run_expectations(sc_, doc, options_.out_dir);
    doc["expect"] = checked.json;
    all_passed = checked.all_passed;
    expect_error = checked.error;
  }
  write_summary(options_.out_dir / "summary.json", doc);
  if (expect_error) throw *expect_error;
  if (exit_code == 0 && !all_passed) exit_code = kExitExpectationFailed;
  if (!options_.quiet) {
    const double steps = static_cast<double>(sim_->state().step);
    fmt::print("done: {} steps in {:.3g} s wall ({:.3g} segment-steps/s), energy balance error "
               "{:.2e}; outputs in {}\n",
               sim_->state().step, wall,
               wall > 0 ? static_cast<double>(m.segments.size()) * steps / wall : 0.0,
               number_or_nan(doc["energy"]["balance_error"]), options_.out_dir.string());
    for (const auto& [link, f] : doc["peak_force"].items())
      fmt::print("  peak_force.{} = {:.6g} N\n", link, number_or_nan(f));
  }
  if (doc["extra"].contains("warnings"))
    for (const auto& w : doc["extra"]["warnings"]) fmt::print(stderr, "warning: {}: {}\n", sc_.file, w.get<std::string>());
  if (!failure.empty()) fmt::print(stderr, "error: {}\n", failure);
  if (stopped)
    fmt::print(stderr, "stopped by {} at t = {:.6g} s (step {}); resume with --resume {}\n",
               doc["stopped"].get<std::string>(), sim_->state().time, sim_->state().step,
               (options_.out_dir / "checkpoints" /
                fmt::format("checkpoint-{:06d}.ckpt", checkpoints_written_)).string());
  return RunOutcome{exit_code, doc};
}

}  // namespace stemsim
