#include "app/phased_run.hpp"

#include <fmt/format.h>

#include <cmath>

namespace stemsim {

bool PhasedRun::first_phase_runs(const Scenario& sc) {
  return sc.phases.empty() || sc.phases.front().motions_run;
}

double PhasedRun::first_phase_damping(const Scenario& sc) {
  return sc.phases.empty() ? 0.0 : sc.phases.front().global_damping;
}

PhasedRun::PhasedRun(const Scenario& sc, const Simulation& sim)
    : has_phases_(!sc.phases.empty()),
      phases_(sc.phases, sim.model().duration, sim.model().time_step),
      watch_(sc.simulation.max_kinetic_to_elastic),
      step_running_(phases_.motions_run()) {
  for (const PhaseSpec& p : sc.phases) phase_names_.push_back(p.name);
  if (sc.bulk) {
    bulk_.emplace(*sc.bulk, sim.model(), sim.state(), sim.link_poses());
    columns_ = {"bulk.density", "bulk.pressure", "bulk.travel"};
  }
  if (sc.bulk || has_phases_ || watch_.bound() > 0.0) columns_.push_back("kinetic_to_elastic");
  if (has_phases_) columns_.push_back("phase");
}

std::vector<double> PhasedRun::record(const Simulation& sim) {
  std::vector<double> out;
  const State& s = sim.state();
  if (bulk_) {
    const BulkReading r =
        bulk_->read(sim.model(), s, sim.link_poses(), sim.link_loads()[bulk_->moving_index()].force);
    out.insert(out.end(), {r.density, r.pressure, r.travel});
    series_.add(s.time, r.density, r.pressure, static_cast<int>(step_phase_), step_running_);
    bulk_stems_behind_ = r.stems_behind;
    bulk_mass_total_ = r.mass_total;
    bulk_mass_ahead_ = r.mass_ahead;
  }
  if (!columns_.empty() && (bulk_ || has_phases_ || watch_.bound() > 0.0))
    out.push_back(kinetic_to_elastic(s.energy));
  if (has_phases_) out.push_back(static_cast<double>(step_phase_));
  return out;
}

bool PhasedRun::after_step(Simulation& sim) {
  watch_.observe(sim.state());
  step_phase_ = phases_.phase_index();
  step_running_ = phases_.motions_run();
  const bool more = phases_.advance(sim.state());
  if (more) {
    sim.set_motions_running(phases_.motions_run());
    sim.set_phase_damping(phases_.damping());
  }
  return more;
}

std::string PhasedRun::progress_label() const {
  if (!has_phases_) return {};
  return fmt::format("{} {}/{}", phases_.phase_name(),
                     std::min(phases_.phase_index() + 1, phases_.phase_count()), phases_.phase_count());
}

std::vector<std::string> PhasedRun::warnings(double mass_scaling) const {
  std::vector<std::string> out = phases_.warnings();
  for (const std::string& w : watch_.warnings(mass_scaling)) out.push_back(w);
  if (bulk_) {
    // A fit that explains little of the loading record is reported as it is, with a warning.
    const nlohmann::json bulk = bulk_summary(series_, phase_names_);
    if (bulk.contains("faborode") && bulk["faborode"]["r2"].get<double>() < 0.9)
      out.push_back(fmt::format("the Faborode fit explains little of the loading record (R^2 = "
                                "{:.3g} over {} records): pressure vs density is not the "
                                "exponential law here (dynamic or too short a loading)",
                                bulk["faborode"]["r2"].get<double>(),
                                bulk["faborode"]["points"].get<int>()));
  }
  if (bulk_ && bulk_stems_behind_ > 0) {
    out.push_back(fmt::format("{} stem(s) ended up behind the pressing link (outside the "
                              "chamber): they are not in bulk.density",
                              bulk_stems_behind_));
  }
  return out;
}

void PhasedRun::summarize(nlohmann::json& doc) const {
  if (has_phases_) {
    nlohmann::json list = nlohmann::json::array();
    for (const PhaseRecord& r : phases_.records()) {
      list.push_back({{"name", r.name},
                      {"start", r.start},
                      {"end", r.end},
                      {"ended_by", r.ended_by},
                      {"motions", r.motions_run ? "run" : "hold"},
                      {"kinetic_to_elastic", std::isfinite(r.kinetic_to_elastic)
                                                 ? nlohmann::json(r.kinetic_to_elastic)
                                                 : nlohmann::json(nullptr)}});
    }
    doc["phases"] = list;
  }
  if (watch_.bound() > 0.0) {
    doc["quasi_static"] = {{"bound", watch_.bound()},
                           {"largest_ratio", std::isfinite(watch_.largest_ratio())
                                                 ? nlohmann::json(watch_.largest_ratio())
                                                 : nlohmann::json(nullptr)},
                           {"time_of_largest", watch_.time_of_largest()},
                           {"moving_steps", watch_.moving_steps()},
                           {"exceeded_steps", watch_.exceeded_steps()},
                           {"passed", watch_.exceeded_steps() == 0}};
  }
  if (bulk_) {
    const nlohmann::json bulk = bulk_summary(series_, phase_names_);
    for (const auto& [key, value] : bulk.items()) doc[key] = value;
    doc["bulk"]["mass_total"] = bulk_mass_total_;
    doc["bulk"]["mass_in_chamber"] = bulk_mass_ahead_;
    doc["bulk"]["stems_outside"] = bulk_stems_behind_;
  }
}

nlohmann::json PhasedRun::save() const {
  return {{"phases", phases_.save()},
          {"watch", watch_.save()},
          {"step_phase", step_phase_},
          {"step_running", step_running_},
          {"bulk_series", {{"time", series_.time}, {"density", series_.density},
                           {"pressure", series_.pressure}, {"phase", series_.phase},
                           {"pressing", std::vector<int>(series_.pressing.begin(), series_.pressing.end())}}},
          {"stems_behind", bulk_stems_behind_},
          {"mass_total", bulk_mass_total_},
          {"mass_ahead", bulk_mass_ahead_}};
}

void PhasedRun::restore(const nlohmann::json& j) {
  phases_.restore(j.at("phases"));
  watch_.restore(j.at("watch"));
  step_phase_ = j.at("step_phase").get<std::size_t>();
  step_running_ = j.at("step_running").get<bool>();
  const auto& b = j.at("bulk_series");
  series_.time = b.at("time").get<std::vector<double>>();
  series_.density = b.at("density").get<std::vector<double>>();
  series_.pressure = b.at("pressure").get<std::vector<double>>();
  series_.phase = b.at("phase").get<std::vector<int>>();
  const auto pressing = b.at("pressing").get<std::vector<int>>();
  series_.pressing.assign(pressing.begin(), pressing.end());
  bulk_stems_behind_ = j.at("stems_behind").get<int>();
  bulk_mass_total_ = j.at("mass_total").get<double>();
  bulk_mass_ahead_ = j.at("mass_ahead").get<double>();
}

void PhasedRun::write_plots(const std::filesystem::path& out_dir) const {
  if (bulk_) write_bulk_plots(out_dir, series_, phase_names_);
}

}  // namespace stemsim
