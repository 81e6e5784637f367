#pragma once
// Timed stepping of one bed: whole-step and per-stage wall time (sim.timer() stages) for a
// thread count, as segment-steps per second.
#include <array>
#include <memory>
#include <vector>

#include "model/model.hpp"
#include "model/stage_timer.hpp"
#include "model/state.hpp"

namespace stemsim::bench {

/// The stages a step is made of (Sensors and Output are not part of Simulation::step).
inline constexpr std::array<Stage, 7> kStepStages = {
    Stage::Machine,     Stage::Joints,    Stage::BodyForces, Stage::Broadphase,
    Stage::Narrowphase, Stage::Integrate, Stage::History};

struct StageFigures {
  int threads = 1;
  long steps = 0;
  long segments = 0;
  double wall_seconds = 0.0;  // s, the whole loop of steps
  double cpu_seconds = 0.0;   // s, process CPU time over the same steps (all threads)
  std::array<double, static_cast<int>(Stage::Count)> stage_seconds{};  // s per stage, summed
  double teardown_seconds = 0.0;  // s, ~Simulation (not part of any step)
  long rebuilds = 0;  // steps whose broadphase rebuilt the pair list (criterion mirrored)

  double segment_steps_per_second() const {
    return wall_seconds > 0.0 ? static_cast<double>(segments) * steps / wall_seconds : 0.0;
  }
  double stage_segment_steps_per_second(Stage s) const {
    const double t = stage_seconds[static_cast<int>(s)];
    return t > 0.0 ? static_cast<double>(segments) * steps / t : 0.0;
  }
};

/// CPU time of this process (s), all threads.
double process_cpu_seconds();

/// Steps a fresh Simulation from `start` with `threads` OpenMP threads: `warmup` untimed
/// steps, then `steps` timed ones. `end` (if not null) receives the final state.
StageFigures time_steps(std::shared_ptr<const Model> model, const State& start, int threads,
                        long warmup, long steps, State* end);

/// Mirrors Broadphase::moved_beyond_skin (sim/broadphase.cpp) from outside: counts the steps
/// after which a segment end or a machine link moved more than skin / 2 since the last rebuild.
class RebuildCounter {
 public:
  RebuildCounter(const Model& model, double skin) : model_(model), skin_(skin) {}
  /// Call after every step; returns true when the next broadphase update rebuilds.
  bool check(const State& state);
  long count() const { return count_; }

 private:
  const Model& model_;
  double skin_;                    // m
  std::vector<Vec3> end0_, end1_;  // m, segment ends at the last rebuild
  std::vector<double> joint_q_;    // m or rad, machine joints at the last rebuild
  long count_ = 0;
};

/// One table row per stage, and the whole step.
void print_stage_table(const StageFigures& f);

}  // namespace stemsim::bench
