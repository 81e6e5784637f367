#include "fit/branches.hpp"

#include <algorithm>

namespace stemsim {

std::string_view branch_kind_name(BranchKind kind) {
  switch (kind) {
    case BranchKind::Virgin:
      return "virgin";
    case BranchKind::Unloading:
      return "unloading";
    case BranchKind::Reloading:
      return "reloading";
  }
  return "?";
}

namespace {

/// Indices of the turning points (extremes), with hysteresis; the last point ends the list.
std::vector<std::size_t> stretch_ends(const std::vector<double>& x, double hysteresis) {
  std::vector<std::size_t> ends;
  bool rising = true;
  std::size_t extreme = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (rising ? x[i] >= x[extreme] : x[i] <= x[extreme]) {
      extreme = i;
    } else if (rising ? x[extreme] - x[i] > hysteresis : x[i] - x[extreme] > hysteresis) {
      ends.push_back(extreme);
      rising = !rising;
      extreme = i;
    }
  }
  if (ends.empty() || ends.back() != x.size() - 1) ends.push_back(x.size() - 1);
  return ends;
}

}  // namespace

std::vector<Branch> split_branches(const std::vector<double>& x, double hysteresis) {
  std::vector<Branch> branches;
  if (x.empty()) return branches;
  if (hysteresis < 0.0) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    hysteresis = 0.005 * (*hi - *lo);
  }
  auto add = [&](BranchKind kind, std::size_t begin, std::size_t end, double history_max,
                 std::size_t peak) {
    if (end <= begin) return;
    if (!branches.empty() && branches.back().kind == kind && branches.back().end == begin) {
      branches.back().end = end;  // same kind continues (e.g. noise below hysteresis)
      return;
    }
    branches.push_back(Branch{kind, begin, end, history_max, peak});
  };

  double history_max = x.front();  // largest displacement so far
  std::size_t peak = 0;            // where it was reached
  std::size_t begin = 0;
  bool rising = true;
  for (const std::size_t stop : stretch_ends(x, hysteresis)) {
    const std::size_t end = stop + 1;
    if (rising) {
      // Reloading while at or below the earlier maximum, virgin once past it.
      std::size_t split = begin;
      const double before = history_max;
      while (split < end && x[split] <= before && begin > 0) ++split;
      add(BranchKind::Reloading, begin, split, before, peak);
      for (std::size_t i = split; i < end; ++i)
        if (x[i] > history_max || i == 0) {
          history_max = x[i];
          peak = i;
        }
      add(BranchKind::Virgin, split, end, before, peak);
    } else {
      add(BranchKind::Unloading, begin, end, history_max, peak);
    }
    begin = end;
    rising = !rising;
  }
  return branches;
}

}  // namespace stemsim
