#include "phases/phase_controller.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stemsim {

double kinetic_to_elastic(const EnergyLedger& energy) {
  const double elastic = energy.elastic();
  if (elastic > 0.0) return energy.kinetic / elastic;
  return energy.kinetic > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

PhaseController::PhaseController(std::vector<PhaseSpec> phases, double duration, double time_step)
    : phases_(std::move(phases)), duration_(duration), time_step_(time_step) {
  if (phases_.empty()) {
    PhaseSpec run;
    run.name = "run";
    run.duration = duration;
    phases_.push_back(run);
  }
}

bool PhaseController::motions_run() const {
  return !finished() && phases_[current_].motions_run;
}

double PhaseController::damping() const {
  return finished() ? 0.0 : phases_[current_].global_damping;
}

const std::string& PhaseController::phase_name() const {
  static const std::string none = "done";
  return finished() ? none : phases_[current_].name;
}

double PhaseController::latest_end() const {
  if (finished()) return records_.empty() ? 0.0 : records_.back().end;
  double t = start_;
  for (std::size_t k = current_; k < phases_.size(); ++k)
    t += phases_[k].has_until ? phases_[k].max_time : phases_[k].duration;
  return std::min(t, duration_);
}

void PhaseController::end_phase(const State& state, const std::string& why) {
  const PhaseSpec& p = phases_[current_];
  records_.push_back({p.name, start_, state.time, why, kinetic_to_elastic(state.energy), p.motions_run});
  if (why == "max_time") {
    warnings_.push_back(fmt::format(
        "phase '{}' ({}:{}) reached max_time {:.6g} s before kinetic/elastic energy fell below "
        "{:.3g} (it was {:.3g} at t = {:.6g} s); the next phase starts from a bed that has not "
        "settled",
        p.name, p.source.file, p.source.line, p.max_time, p.until_kinetic_to_elastic,
        records_.back().kinetic_to_elastic, state.time));
  }
  ++current_;
  start_ = state.time;
}

nlohmann::json PhaseController::save() const {
  nlohmann::json records = nlohmann::json::array();
  for (const PhaseRecord& r : records_)
    records.push_back({{"name", r.name}, {"start", r.start}, {"end", r.end},
                       {"ended_by", r.ended_by}, {"kinetic_to_elastic", r.kinetic_to_elastic},
                       {"motions_run", r.motions_run}});
  return {{"current", current_}, {"start", start_}, {"records", records}, {"warnings", warnings_}};
}

void PhaseController::restore(const nlohmann::json& j) {
  current_ = j.at("current").get<std::size_t>();
  start_ = j.at("start").get<double>();
  records_.clear();
  for (const auto& r : j.at("records"))
    records_.push_back({r.at("name").get<std::string>(), r.at("start").get<double>(),
                        r.at("end").get<double>(), r.at("ended_by").get<std::string>(),
                        r.at("kinetic_to_elastic").is_number()
                            ? r.at("kinetic_to_elastic").get<double>()
                            : std::numeric_limits<double>::infinity(),
                        r.at("motions_run").get<bool>()});
  warnings_ = j.at("warnings").get<std::vector<std::string>>();
}

bool PhaseController::advance(const State& state) {
  if (finished()) return false;
  const double half_step = 0.5 * step_of(state);
  const double t = state.time;
  if (t >= duration_ - half_step) {
    // The run's cap (simulation.duration) ends the phase and all later ones.
    end_phase(state, phases_[current_].has_until || t < start_ + phases_[current_].duration - half_step
                         ? "run_end"
                         : "duration");
    current_ = phases_.size();
    return false;
  }
  const PhaseSpec& p = phases_[current_];
  const double elapsed = t - start_;
  if (p.has_until) {
    if (elapsed >= p.min_time - half_step && state.energy.elastic() > 0.0 &&
        kinetic_to_elastic(state.energy) < p.until_kinetic_to_elastic) {
      end_phase(state, "kinetic_to_elastic");
    } else if (elapsed >= p.max_time - half_step) {
      end_phase(state, "max_time");
    }
  } else if (elapsed >= p.duration - half_step) {
    end_phase(state, "duration");
  }
  return !finished();
}

}  // namespace stemsim
