#pragma once
// Loops shorter than this run on one thread: an OpenMP fork/join costs microseconds, more
// than a small stem's whole step.
namespace stemsim {
inline constexpr long kParallelMinItems = 2048;
}  // namespace stemsim
