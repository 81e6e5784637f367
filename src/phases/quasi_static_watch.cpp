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

std::vector<std::string> QuasiStaticWatch::warnings(double mass_scaling) const {
  if (exceeded_steps_ == 0) return {};
  return {fmt::format(
      "not quasi-static: kinetic/elastic energy exceeded {:.3g} while the machine moved in {} of "
      "{} steps (first at t = {:.6g} s, largest {:.3g} at t = {:.6g} s); mass scaling {:.3g} is "
      "too high for that speed (lower simulation.mass_scaling or the machine speed)",
      bound_, exceeded_steps_, moving_steps_, t_first_, largest_, t_largest_, mass_scaling)};
}

}  // namespace stemsim
