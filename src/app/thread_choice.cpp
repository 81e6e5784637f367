#include "app/thread_choice.hpp"

#include <omp.h>

#include <algorithm>

#include <fmt/format.h>

#include "core/parallel.hpp"

namespace stemsim {

ThreadChoice choose_threads(int requested, std::size_t segments) {
  if (requested > 0) return {requested, "--threads"};
  if (segments < static_cast<std::size_t>(kParallelMinItems)) {
    return {1, fmt::format("automatic: {} segments < {}", segments, kParallelMinItems)};
  }
  const int available = omp_get_max_threads();
  const int all = std::min(available, kMaxThreads);  // OMP_NUM_THREADS may ask for more
  if (all < available)
    return {all, fmt::format("automatic: {} segments, {} of {} threads (the most a run uses)", segments, all, available)};
  return {all, fmt::format("automatic: {} segments, {} threads available", segments, all)};
}

}  // namespace stemsim
