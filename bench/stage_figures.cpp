#include "stage_figures.hpp"

#include <chrono>
#include <fmt/format.h>
#include <omp.h>

#include "sim/simulation.hpp"

namespace stemsim::bench {

StageFigures time_steps(std::shared_ptr<const Model> model, const State& start, int threads,
                        long warmup, long steps, State* end) {
  omp_set_num_threads(threads);
  StageFigures f;
  f.threads = threads;
  f.steps = steps;
  f.segments = static_cast<long>(model->segments.size());
  Simulation sim(model, start);
  for (long i = 0; i < warmup; ++i) sim.step();
  const StageTimer before = sim.timer();
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) sim.step();
  f.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) {
    const auto stage = static_cast<Stage>(s);
    f.stage_seconds[s] = sim.timer().seconds(stage) - before.seconds(stage);
  }
  if (end) *end = sim.state();
  return f;
}

void print_stage_table(const StageFigures& f) {
  fmt::print("  threads {}: {} steps of {} segments in {:.3f} s\n", f.threads, f.steps, f.segments,
             f.wall_seconds);
  fmt::print("    {:<12} {:>10} {:>8} {:>16}\n", "stage", "ms/step", "share", "segment-steps/s");
  double staged = 0.0;
  for (Stage s : kStepStages) {
    const double t = f.stage_seconds[static_cast<int>(s)];
    staged += t;
    fmt::print("    {:<12} {:>10.3f} {:>7.1f}% {:>16.4g}\n", kStageNames[static_cast<int>(s)],
               1e3 * t / f.steps, 100.0 * t / f.wall_seconds, f.stage_segment_steps_per_second(s));
  }
  const double other = f.wall_seconds - staged;
  fmt::print("    {:<12} {:>10.3f} {:>7.1f}%\n", "(untimed)", 1e3 * other / f.steps,
             100.0 * other / f.wall_seconds);
  fmt::print("    {:<12} {:>10.3f} {:>7.1f}% {:>16.4g}\n", "whole step", 1e3 * f.wall_seconds / f.steps,
             100.0, f.segment_steps_per_second());
}

}  // namespace stemsim::bench
