#include "app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace stemsim {

ProgressLine::ProgressLine(bool enabled, double duration, double start_time, std::int64_t start_step)
    : enabled_(enabled && ::isatty(STDOUT_FILENO)),
      duration_(duration),
      start_time_(start_time),
      start_step_(start_step),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressLine::update(double time, std::int64_t steps, const std::string& phase, double end) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double done = time - start_time_;
  const double rate = wall > 0 ? static_cast<double>(steps - start_step_) / wall : 0.0;
  if (end > 0.0) duration_ = end;
  // ETA at the mean rate of simulated time so far; with an energy criterion pending it is the
  // longest the run can take (the phase counts at its max_time).
  const double eta = done > 0 ? wall * (duration_ - time) / done : 0.0;
  const std::string label = phase.empty() ? std::string() : "[" + phase + "] ";
  std::printf("\r  %st = %.4g / %.4g s   %.3g steps/s   ETA %.0f s%s   ", label.c_str(), time,
              duration_, rate, eta, phase.empty() ? "" : " (at most)");
  std::fflush(stdout);
}

void ProgressLine::finish() {
  if (!enabled_) return;
  std::printf("\r%80s\r", "");
  std::fflush(stdout);
}

}  // namespace stemsim
