#pragma once
// Shared-memory parallel loops (OpenMP) that give the same result for any thread count.
#include <omp.h>

#include <algorithm>
#include <vector>

namespace stemsim {

/// Loops shorter than this run on one thread: an OpenMP fork/join costs microseconds, more
/// than a small stem's whole step.
inline constexpr long kParallelMinItems = 2048;

/// Runs `emit(i, out)` for i in [0, n), each call appending its items to `out`, and appends
/// all items to `all` in the order of i: every thread fills one contiguous block of i (a
/// static schedule without chunk size gives thread t the t-th block), the blocks are joined in
/// thread order. The result does not depend on the thread count. `all` keeps its capacity, so
/// a list rebuilt again and again is not reallocated.
template <class Item, class Emit>
void append_in_index_order(long n, Emit&& emit, std::vector<Item>& all,
                           long min_parallel = kParallelMinItems) {
  const int threads = n >= min_parallel ? omp_get_max_threads() : 1;
  if (threads == 1) {
    for (long i = 0; i < n; ++i) emit(i, all);
    return;
  }
  std::vector<std::vector<Item>> blocks(static_cast<std::size_t>(threads));
  std::vector<long> first_index(static_cast<std::size_t>(threads), n);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    std::vector<Item>& out = blocks[static_cast<std::size_t>(t)];
    bool first = true;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (first) {
        first_index[static_cast<std::size_t>(t)] = i;
        first = false;
      }
      emit(i, out);
    }
  }
  // Blocks in the order of their first index (the static schedule makes that thread order;
  // sorting the few block starts makes it independent of that guarantee).
  std::vector<int> order(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) order[static_cast<std::size_t>(t)] = t;
  std::sort(order.begin(), order.end(), [&](int x, int y) { return first_index[x] < first_index[y]; });
  std::size_t total = all.size();
  for (const auto& b : blocks) total += b.size();
  if (all.capacity() < total) all.reserve(total + total / 8);  // room for the next rebuild
  for (int t : order) all.insert(all.end(), blocks[t].begin(), blocks[t].end());
}

}  // namespace stemsim
