#pragma once
// Splitting a load–unload–reload record into branches (interface.md: "several load–unload
// cycles in one file are split into branches automatically"; physics.md §2 history):
//   virgin     displacement grows past every earlier value (the virgin curve f_v),
//   unloading  displacement decreases (f_u below d_max),
//   reloading  displacement grows again but stays below the earlier maximum (f_u again).
#include <cstddef>
#include <string_view>
#include <vector>

namespace stemsim {

enum class BranchKind { Virgin, Unloading, Reloading };

std::string_view branch_kind_name(BranchKind kind);  // "virgin", "unloading", "reloading"

struct Branch {
  BranchKind kind = BranchKind::Virgin;
  std::size_t begin = 0, end = 0;  // point indices [begin, end)
  double history_max = 0.0;        // m: largest displacement before this branch's first point
  std::size_t peak_index = 0;      // unloading: the point where that maximum was reached
};

/// Branches covering every point once, in order. The direction turns only when the
/// displacement has moved back by more than `hysteresis` (m) from its last extreme, so noise
/// does not cut a branch; hysteresis < 0 means 0.5% of the displacement range. Points of a
/// rising stretch up to the earlier maximum are reloading, those past it virgin.
std::vector<Branch> split_branches(const std::vector<double>& displacement,
                                   double hysteresis = -1.0);

}  // namespace stemsim
