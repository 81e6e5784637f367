#include "machine/motion_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/input_error.hpp"

namespace stemsim {

namespace {
using Type = MotionProfileSpec::Type;

[[noreturn]] void reject(const MotionProfileSpec& spec, const std::string& field,
                         const std::string& expected, const std::string& got) {
  const std::string key = spec.source.key.empty() ? field : spec.source.key + "." + field;
  throw InputError(spec.source.file, spec.source.line, key, expected, got);
}

/// Index i of the table segment [time[i], time[i+1]) holding tau; tau inside the table.
std::size_t segment_of(const std::vector<double>& time, double tau) {
  const auto it = std::upper_bound(time.begin(), time.end(), tau);
  return std::min<std::size_t>(static_cast<std::size_t>(it - time.begin()) - 1, time.size() - 2);
}
}  // namespace

MotionProfile::MotionProfile(const MotionProfileSpec& spec) : spec_(spec) {
  switch (spec_.type) {
    case Type::Cycles: {
      if (spec_.velocity == 0.0) reject(spec_, "velocity", "a non-zero speed", "0");
      double tau = 0.0;
      for (double amplitude : spec_.amplitudes) {
        if (!(amplitude > 0.0))
          reject(spec_, "amplitudes", "positive amplitudes", std::to_string(amplitude));
        tau += amplitude / std::abs(spec_.velocity);
        turn_time_.push_back(tau);  // reached sign(v) A
        tau += amplitude / std::abs(spec_.velocity);
        turn_time_.push_back(tau);  // back at 0
      }
      break;
    }
    case Type::Table: {
      const auto& time = spec_.table_time;
      if (time.empty() || time.size() != spec_.table_position.size())
        reject(spec_, "file", "a table of (time, position) rows",
               std::to_string(time.size()) + " times and " +
                   std::to_string(spec_.table_position.size()) + " positions");
      for (std::size_t i = 1; i < time.size(); ++i)
        if (!(time[i] > time[i - 1]))
          reject(spec_, "file", "strictly increasing times",
                 "time " + std::to_string(time[i]) + " after " + std::to_string(time[i - 1]));
      break;
    }
    case Type::Crank:
      if (!(spec_.radius > 0.0)) reject(spec_, "radius", "a positive crank radius", "<= 0");
      if (!(spec_.rod > spec_.radius))
        reject(spec_, "rod", "a rod longer than the crank radius",
               std::to_string(spec_.rod) + " <= " + std::to_string(spec_.radius));
      if (!(spec_.rpm >= 0.0)) reject(spec_, "rpm", "a non-negative speed", "< 0");
      break;
    case Type::Ramp:
    case Type::Hold:
      break;
    case Type::Force:
    case Type::Spring:
      // A load-driven joint has no prescribed motion (LoadDrivenLaw integrates it).
      throw std::invalid_argument("MotionProfile: a force or spring profile prescribes no motion");
  }
}

double MotionProfile::position(double t) const {
  const double tau = std::max(t - spec_.start_time, 0.0);
  switch (spec_.type) {
    case Type::Ramp:
      return spec_.velocity * tau;
    case Type::Cycles:
      return cycles_position(tau);
    case Type::Table: {
      const auto& time = spec_.table_time;
      const auto& pos = spec_.table_position;
      if (tau <= time.front()) return pos.front();
      if (tau >= time.back()) return pos.back();
      const std::size_t i = segment_of(time, tau);
      const double s = (tau - time[i]) / (time[i + 1] - time[i]);
      return pos[i] + s * (pos[i + 1] - pos[i]);
    }
    case Type::Crank: {
      const double omega = 2.0 * std::numbers::pi * spec_.rpm / 60.0;  // rad/s
      return crank_x(spec_.phase + omega * tau) - crank_x(spec_.phase);
    }
    case Type::Hold:
    case Type::Force:
    case Type::Spring:
      return 0.0;
  }
  return 0.0;
}

double MotionProfile::velocity(double t) const {
  const double tau = t - spec_.start_time;
  if (tau < 0.0) return 0.0;
  switch (spec_.type) {
    case Type::Ramp:
      return spec_.velocity;
    case Type::Cycles:
      return cycles_velocity(tau);
    case Type::Table: {
      const auto& time = spec_.table_time;
      if (time.size() < 2 || tau < time.front() || tau >= time.back()) return 0.0;
      const std::size_t i = segment_of(time, tau);
      return (spec_.table_position[i + 1] - spec_.table_position[i]) / (time[i + 1] - time[i]);
    }
    case Type::Crank: {
      const double omega = 2.0 * std::numbers::pi * spec_.rpm / 60.0;  // rad/s
      return crank_dx_dtheta(spec_.phase + omega * tau) * omega;
    }
    case Type::Hold:
    case Type::Force:
    case Type::Spring:
      return 0.0;
  }
  return 0.0;
}

double MotionProfile::duration_hint() const {
  switch (spec_.type) {
    case Type::Cycles:
      return spec_.start_time + (turn_time_.empty() ? 0.0 : turn_time_.back());
    case Type::Table:
      return spec_.start_time + spec_.table_time.back();
    case Type::Crank:
      return spec_.rpm > 0.0 ? spec_.start_time + 60.0 / spec_.rpm : 0.0;
    case Type::Ramp:
    case Type::Hold:
    case Type::Force:
    case Type::Spring:
      return 0.0;
  }
  return 0.0;
}

MotionProfile::Range MotionProfile::position_range(double t_end) const {
  std::vector<double> times = {0.0, t_end};
  const double t0 = spec_.start_time;
  auto add = [&](double tau) {
    if (t0 + tau >= 0.0 && t0 + tau <= t_end) times.push_back(t0 + tau);
  };
  add(0.0);
  switch (spec_.type) {
    case Type::Cycles:
      for (const double tau : turn_time_) add(tau);
      break;
    case Type::Table:
      for (const double tau : spec_.table_time) add(tau);
      break;
    case Type::Crank: {
      // dx/dtheta = -r sin(theta) (1 + r cos(theta) / sqrt(l^2 - r^2 sin^2 theta)) vanishes
      // only at sin(theta) = 0 (the bracket is positive for l > r): the dead centres k pi.
      const double omega = 2.0 * std::numbers::pi * spec_.rpm / 60.0;  // rad/s
      if (omega > 0.0) {
        const double theta_end = spec_.phase + omega * std::max(0.0, t_end - t0);
        for (double k = std::ceil(spec_.phase / std::numbers::pi); k * std::numbers::pi <= theta_end; k += 1.0)
          add((k * std::numbers::pi - spec_.phase) / omega);
      }
      break;
    }
    case Type::Ramp:
    case Type::Hold:
    case Type::Force:
    case Type::Spring:
      break;
  }
  Range r;
  r.lowest = r.highest = position(0.0);
  for (const double t : times) {
    const double x = position(t);
    if (x < r.lowest) {
      r.lowest = x;
      r.t_lowest = t;
    }
    if (x > r.highest) {
      r.highest = x;
      r.t_highest = t;
    }
  }
  return r;
}

double MotionProfile::cycles_position(double tau) const {
  // Half-cycle k runs from turn_time_[k-1] to turn_time_[k]: outward when k is even.
  const auto it = std::upper_bound(turn_time_.begin(), turn_time_.end(), tau);
  if (it == turn_time_.end()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(it - turn_time_.begin());
  const double speed = std::abs(spec_.velocity), sign = spec_.velocity > 0.0 ? 1.0 : -1.0;
  const double begin = k == 0 ? 0.0 : turn_time_[k - 1];
  const double amplitude = spec_.amplitudes[k / 2];
  const double travelled = speed * (tau - begin);
  return sign * (k % 2 == 0 ? travelled : amplitude - travelled);
}

double MotionProfile::cycles_velocity(double tau) const {
  const auto it = std::upper_bound(turn_time_.begin(), turn_time_.end(), tau);
  if (it == turn_time_.end()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(it - turn_time_.begin());
  return k % 2 == 0 ? spec_.velocity : -spec_.velocity;
}

double MotionProfile::crank_x(double theta) const {
  // physics.md §4: x(theta) = r cos theta + sqrt(l^2 - r^2 sin^2 theta).
  const double r = spec_.radius, l = spec_.rod, s = std::sin(theta);
  return r * std::cos(theta) + std::sqrt(l * l - r * r * s * s);
}

double MotionProfile::crank_dx_dtheta(double theta) const {
  // dx/dtheta = -r sin theta - r^2 sin theta cos theta / sqrt(l^2 - r^2 sin^2 theta).
  const double r = spec_.radius, l = spec_.rod, s = std::sin(theta), c = std::cos(theta);
  return -r * s - r * r * s * c / std::sqrt(l * l - r * r * s * s);
}

}  // namespace stemsim
