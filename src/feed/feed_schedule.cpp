#include "feed/feed_schedule.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "model/machine_model.hpp"

namespace stemsim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// x wrapped into [0, 2 pi); within 1e-12 of 2 pi counts as 0 (a crank started retracted).
double wrap(double x) {
  double w = std::fmod(x, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  if (kTwoPi - w < 1e-12) w = 0.0;
  return w;
}

}  // namespace

FeedSchedule::FeedSchedule(const Scenario& sc, const Model& model) {
  const FeedSpec& feed = *sc.feed;
  const auto fail = [&](const std::string& expected) {
    throw InputError(feed.source.file, feed.source.line, feed.source.key + ".joint", expected,
                     "'" + feed.joint + "'");
  };
  if (!model.machine) fail("a joint of the scenario's machine (there is none)");
  const MachineDescription& d = model.machine->description;
  joint_ = d.find_joint(feed.joint);
  if (joint_ < 0) fail("the name of a joint of " + d.file);
  const MotionProfileSpec* crank = nullptr;
  for (const MotionSpec& m : sc.motion)
    if (m.joint == feed.joint && m.profile.type == MotionProfileSpec::Type::Crank) crank = &m.profile;
  if (!crank || !(crank->rpm > 0.0)) fail("a joint whose crank turns (rpm > 0)");
  start_ = crank->start_time;
  omega_ = kTwoPi * crank->rpm / 60.0;
  phase_ = crank->phase;
  // The crank drives the plunger from behind: retracted is the slider nearest the crank
  // axle, theta = pi (x = l - r), whatever the machine's geometry.
  retracted_ = std::numbers::pi;
  first_ = start_ + wrap(retracted_ - phase_) / omega_;
}

double FeedSchedule::period() const { return kTwoPi / omega_; }

double FeedSchedule::charge_time(int n) const { return first_ + n * period(); }

int FeedSchedule::charges_due(double t, double tolerance) const {
  if (t + tolerance < first_) return 0;
  return static_cast<int>(std::floor((t + tolerance - first_) / period())) + 1;
}

double FeedSchedule::angle_from_retracted(double t) const {
  const double tau = std::max(t - start_, 0.0);
  return wrap(phase_ + omega_ * tau - retracted_);
}

int FeedSchedule::stroke_at(double t) const { return charges_due(t, 0.0); }

}  // namespace stemsim
