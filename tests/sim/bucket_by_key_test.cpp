// core/parallel.hpp bucket_by_key: a counting sort into rows that gives the same rows, in
// index order, for any thread count (the deterministic per-segment contact rows).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/parallel.hpp"

namespace stemsim {
namespace {

TEST(BucketByKey, RowsHoldEachKeysItemsInIndexOrderForAnyThreadCount) {
  constexpr long kKeys = 997, kItems = 50000;
  std::mt19937 rng(11);
  std::uniform_int_distribution<long> key_of(0, kKeys - 1);
  std::vector<long> key(kItems);
  for (long& k : key) k = key_of(rng);
  key[17] = key[18] = key[4000];  // some keys shared across thread blocks

  // Expected: row k lists the items with key k in increasing index, each item twice as in the
  // contact rows (2 i and 2 i + 1 under two keys: its own and the next one).
  std::vector<std::vector<int>> expected(kKeys);
  for (long i = 0; i < kItems; ++i) {
    expected[key[i]].push_back(static_cast<int>(2 * i));
    expected[(key[i] + 1) % kKeys].push_back(static_cast<int>(2 * i + 1));
  }
  for (const int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    std::vector<int> start, values;
    bucket_by_key(
        kKeys, threads,
        [&](int t, auto&& put) {
          const auto [first, last] = thread_block(kItems, threads, t);
          for (long i = first; i < last; ++i) {
            put(key[i], static_cast<int>(2 * i));
            put((key[i] + 1) % kKeys, static_cast<int>(2 * i + 1));
          }
        },
        start, values);
    ASSERT_EQ(start.size(), static_cast<std::size_t>(kKeys + 1));
    ASSERT_EQ(values.size(), static_cast<std::size_t>(2 * kItems));
    for (long k = 0; k < kKeys; ++k) {
      const std::vector<int> row(values.begin() + start[k], values.begin() + start[k + 1]);
      ASSERT_EQ(row, expected[k]) << "key " << k;
    }
  }
}

TEST(BucketByKey, ThreadBlocksCoverTheRangeOnceInOrder) {
  for (const long n : {0L, 1L, 7L, 1000L})
    for (const int threads : {1, 2, 3, 8}) {
      long next = 0;
      for (int t = 0; t < threads; ++t) {
        const auto [first, last] = thread_block(n, threads, t);
        EXPECT_EQ(first, next);
        EXPECT_LE(first, last);
        next = last;
      }
      EXPECT_EQ(next, n);
    }
}

}  // namespace
}  // namespace stemsim
