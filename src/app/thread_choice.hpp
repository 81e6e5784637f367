#pragma once
// How many threads a run uses when --threads does not say (issue 13, README "Threads").
#include <cstddef>
#include <string>

namespace stemsim {

struct ThreadChoice {
  int threads = 1;
  std::string reason;  // printed in the banner and summary.json `thread_choice`
};

/// `requested` > 0 forces that many. Otherwise one thread for a model below
/// kParallelMinItems segments (every per-segment loop of a step is serial there, and the
/// fork/join of the contact loop costs more than it shares out: a 500-segment bed ran 0.75 s
/// on one thread and 20 s on two on this loaded 2-core machine), else OpenMP's maximum
/// (all cores, or OMP_NUM_THREADS), at most kMaxThreads (core/parallel.hpp).
ThreadChoice choose_threads(int requested, std::size_t segments);

}  // namespace stemsim
