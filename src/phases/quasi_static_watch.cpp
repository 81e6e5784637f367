#include "phases/quasi_static_watch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "phases/phase_controller.hpp"

namespace stemsim {

void QuasiStaticWatch::observe(const State& state) {
  if (bound_ <= 0.0 || !state.motions_running) return;
  const bool moving = std::any_of(state.machine_velocity.begin(), state.machine_velocity.end(),
                                  [](double v) { return v != 0.0; });
  if (!moving || !(state.energy.elastic() > 0.0)) return;
  ++moving_steps_;
  const double ratio = kinetic_to_elastic(state.energy);
  if (ratio > largest_) {
    largest_ = ratio;
    t_largest_ = state.time;
  }
  if (ratio > bound_) {
    if (exceeded_steps_ == 0) t_first_ = state.time;
    ++exceeded_steps_;
  }
}

nlohmann::json QuasiStaticWatch::save() const {
  return {{"moving", moving_steps_}, {"exceeded", exceeded_steps_},
          {"largest", std::isfinite(largest_) ? nlohmann::json(largest_) : nlohmann::json(nullptr)},
          {"t_largest", t_largest_}, {"t_first", t_first_}};
}

void QuasiStaticWatch::restore(const nlohmann::json& j) {
  moving_steps_ = j.at("moving").get<long long>();
  exceeded_steps_ = j.at("exceeded").get<long long>();
  largest_ = j.at("largest").is_number() ? j.at("largest").get<double>() : INFINITY;
  t_largest_ = j.at("t_largest").get<double>();
  t_first_ = j.at("t_first").get<double>();
}

std::vector<std::string> QuasiStaticWatch::warnings(double mass_scaling) const {
  if (exceeded_steps_ == 0) return {};
  return {fmt::format(
      "not quasi-static: kinetic/elastic energy exceeded {:.3g} while the machine moved in {} of "
      "{} steps (first at t = {:.6g} s, largest {:.3g} at t = {:.6g} s); mass scaling {:.3g} is "
      "too high for that speed (lower simulation.mass_scaling or the machine speed)",
      bound_, exceeded_steps_, moving_steps_, t_first_, largest_, t_largest_, mass_scaling)};
}

}  // namespace stemsim
