#include "stage_figures.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "collision/broadphase.hpp"
#include "sim/simulation.hpp"

namespace stemsim::bench {

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

StageFigures time_steps(std::shared_ptr<const Model> model, const State& start, int threads,
                        long warmup, long steps, State* end) {
  omp_set_num_threads(threads);
  StageFigures f;
  f.threads = threads;
  f.steps = steps;
  f.segments = static_cast<long>(model->segments.size());
  auto owned = std::make_unique<Simulation>(model, start);
  Simulation& sim = *owned;
  for (long i = 0; i < warmup; ++i) sim.step();
  RebuildCounter rebuilds(*model, verlet_skin(*model));  // skin as in DemContactStage
  rebuilds.check(sim.state());
  const StageTimer before = sim.timer();
  for (long i = 0; i < steps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_seconds();
    sim.step();
    f.cpu_seconds += process_cpu_seconds() - c0;
    f.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rebuilds.check(sim.state());  // untimed
  }
  f.rebuilds = rebuilds.count() - 1;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) {
    const auto stage = static_cast<Stage>(s);
    f.stage_seconds[s] = sim.timer().seconds(stage) - before.seconds(stage);
  }
  if (end) *end = sim.state();
  const auto d0 = std::chrono::steady_clock::now();
  owned.reset();
  f.teardown_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - d0).count();
  return f;
}

bool RebuildCounter::check(const State& state) {
  const auto& seg = model_.segments;
  const double limit2 = 0.25 * skin_ * skin_;
  bool moved = end0_.empty();
  if (!moved) {
    for (std::size_t i = 0; i < seg.size() && !moved; ++i) {
      const Vec3 half = state.orientation[i] * Vec3(seg.half_length[i], 0, 0);
      moved = (state.position[i] - half - end0_[i]).squaredNorm() > limit2 ||
              (state.position[i] + half - end1_[i]).squaredNorm() > limit2;
    }
    // Prismatic machine joints: a link moves by the change of its joint position (the bench
    // box has only translations; a revolute joint would need the link's extent too).
    for (std::size_t j = 0; j < joint_q_.size() && !moved; ++j) {
      moved = std::abs(state.machine_position[j] - joint_q_[j]) > 0.5 * skin_;
    }
  }
  if (!moved) return false;
  end0_.resize(seg.size());
  end1_.resize(seg.size());
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const Vec3 half = state.orientation[i] * Vec3(seg.half_length[i], 0, 0);
    end0_[i] = state.position[i] - half;
    end1_[i] = state.position[i] + half;
  }
  joint_q_ = state.machine_position;
  ++count_;
  return true;
}

void print_stage_table(const StageFigures& f) {
  fmt::print(
      "  threads {}: {} steps of {} segments in {:.3f} s wall, {:.3f} s CPU "
      "({:.2f} cores busy), {} pair-list rebuilds\n",
      f.threads, f.steps, f.segments, f.wall_seconds, f.cpu_seconds, f.cpu_seconds / f.wall_seconds,
      f.rebuilds);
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
  fmt::print("    {:<12} {:>10.3f} {:>7.1f}% {:>16.4g}\n", "whole step",
             1e3 * f.wall_seconds / f.steps, 100.0, f.segment_steps_per_second());
  if (f.threads == 1) {
    fmt::print("    {:<12} {:>10.3f} {:>8} {:>16.4g}  (per CPU second: the rate of an idle core)\n",
               "CPU time", 1e3 * f.cpu_seconds / f.steps, "", f.segments * f.steps / f.cpu_seconds);
  }
  // A step without a pair-list rebuild costs about the whole step minus the broadphase share.
  const double broad = f.stage_seconds[static_cast<int>(Stage::Broadphase)];
  if (f.rebuilds > 0) {
    fmt::print("    {:<12} {:>10.3f} ms per rebuild (broadphase time / rebuilds)\n", "rebuild",
               1e3 * broad / f.rebuilds);
  }
  const double no_rebuild = (f.wall_seconds - broad) / f.steps;
  fmt::print("    {:<12} {:>10.3f} {:>8} {:>16.4g}\n", "w/o rebuilds", 1e3 * no_rebuild, "",
             f.segments / no_rebuild);
  fmt::print("    destroying the Simulation took {:.2f} s (not in the figures)\n",
             f.teardown_seconds);
}

}  // namespace stemsim::bench
