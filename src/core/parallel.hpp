#pragma once
// Shared-memory parallel loops (OpenMP) that give the same result for any thread count.
#include <omp.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace stemsim {

/// Loops shorter than this run on one thread: an OpenMP fork/join costs microseconds, more
/// than a small stem's whole step.
inline constexpr long kParallelMinItems = 2048;

/// Most threads a run may use: the contact stage tags each contact's force list with its
/// thread in one byte (contact_stage.cpp). `--threads` is checked against it when it is read.
inline constexpr int kMaxThreads = 254;

/// Runs body() on a team of `threads` threads (an OpenMP parallel region; inside, `omp for`,
/// `omp barrier` and `omp single` share the work), or directly on this thread when threads <= 1.
/// A region is never entered for one thread: in this VM even `#pragma omp parallel if(false)`
/// costs a futex system call, 2 us measured, more than a 10-segment model's whole stage.
template <class Body>
void parallel_region(int threads, Body&& body) {
  if (threads <= 1) {
    body();
    return;
  }
#pragma omp parallel num_threads(threads)
  body();
}

/// body(i) for i in [0, n): on all threads in static blocks when n >= min_parallel and more than
/// one thread is allowed, else a plain loop (no OpenMP region, see parallel_region).
template <class Body>
void parallel_for(long n, Body&& body, long min_parallel = kParallelMinItems) {
  if (n < min_parallel || omp_get_max_threads() == 1) {
    for (long i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) body(i);
}

/// One thread's own buffer, alone on its cache lines: the headers of neighbouring vectors in
/// one array share a line, and two threads growing them (push_back writes the end pointer)
/// would pass that line back and forth on every write (false sharing).
template <class T>
struct alignas(64) ThreadBuffer {
  T items;
};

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
  std::vector<ThreadBuffer<std::vector<Item>>> blocks(static_cast<std::size_t>(threads));
  std::vector<long> first_index(static_cast<std::size_t>(threads), n);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    std::vector<Item>& out = blocks[static_cast<std::size_t>(t)].items;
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
  for (const auto& b : blocks) total += b.items.size();
  if (all.capacity() < total) all.reserve(total + total / 8);  // room for the next rebuild
  for (int t : order) all.insert(all.end(), blocks[t].items.begin(), blocks[t].items.end());
}

/// Counting sort of items into rows by key, on `threads` threads: `visit(t, put)` calls
/// `put(key, value)` for thread t's items (keys in [0, keys)), and is called twice per thread
/// with the same items in the same order (once to count, once to place). Row k of `values` is
/// [row_start[k], row_start[k + 1]); inside a row, thread 0's items come first, each thread's
/// in its visiting order. With items split into thread blocks in index order, that is index
/// order, for any thread count.
template <class Offset, class Value, class Visit>
void bucket_by_key(long keys, int threads, Visit&& visit, std::vector<Offset>& row_start,
                   std::vector<Value>& values) {
  const auto rows = static_cast<std::size_t>(keys) + 1;
  std::vector<Offset> slot(static_cast<std::size_t>(threads) * rows, 0);  // [thread][key + 1]
  row_start.assign(rows, 0);
  parallel_region(threads, [&] {
    // The runtime may give fewer threads than asked: a thread then takes several parts t.
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
    for (int t = me; t < threads; t += team) {
      Offset* mine = slot.data() + static_cast<std::size_t>(t) * rows;
      visit(t, [&](long key, const Value&) { ++mine[key + 1]; });
    }
#pragma omp barrier
#pragma omp single
    {
      // slot[t][key + 1], from a count, becomes thread t's first place in the key's row.
      for (long k = 0; k < keys; ++k) {
        Offset at = row_start[k];
        for (int u = 0; u < threads; ++u) {
          Offset& c = slot[static_cast<std::size_t>(u) * rows + k + 1];
          const Offset here = c;
          c = at;
          at += here;
        }
        row_start[k + 1] = at;
      }
      values.resize(static_cast<std::size_t>(row_start[keys]));
    }
    for (int t = me; t < threads; t += team) {
      Offset* mine = slot.data() + static_cast<std::size_t>(t) * rows;
      visit(t, [&](long key, const Value& v) { values[mine[key + 1]++] = v; });
    }
  });
}

/// The sum of `term(i, sum)` over i in [0, n) (each call adds item i's share to `sum`), taken
/// in blocks of a fixed size, each summed in index order, and the block sums in block order:
/// bit-identical for any thread count (an OpenMP reduction adds per-thread partial sums, whose
/// rounding depends on how many threads there were). `Sum` needs `+=`.
template <class Sum, class Term>
Sum sum_in_index_order(long n, Term&& term, long min_parallel = kParallelMinItems) {
  constexpr long kBlock = 512;
  const long blocks = (n + kBlock - 1) / kBlock;
  std::vector<Sum> block_sum(static_cast<std::size_t>(blocks));
  // Parallel over blocks once the items (not the blocks) reach min_parallel.
  parallel_for(
      blocks,
      [&](long b) {
        Sum sum{};
        for (long i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) term(i, sum);
        block_sum[static_cast<std::size_t>(b)] = sum;
      },
      n >= min_parallel ? 1 : std::numeric_limits<long>::max());
  Sum total{};
  for (const Sum& sum : block_sum) total += sum;
  return total;
}

/// The t-th of `threads` contiguous blocks of [0, n): [first, last).
inline std::pair<long, long> thread_block(long n, int threads, int t) {
  return {n * t / threads, n * (t + 1) / threads};
}

}  // namespace stemsim
