#include "contact_stage/plastic_work_ledger.hpp"

#include <algorithm>
#include <omp.h>

#include "core/parallel.hpp"

namespace stemsim {

double location_plastic_work(const PlasticLaw& law, double d_max, bool damaged, bool starts_damaged) {
  if (!(d_max > 0.0)) return 0.0;
  double w = law.curves(damaged).plastic_work(d_max);
  if (damaged && !starts_damaged && law.has_own_damaged_set()) {
    // Loaded on the intact curve up to d_crack, then on the damaged one: the force drop at
    // d_crack released the difference of the two virgin energies there.
    const double d_crack = law.crack_deformation();
    w += law.curves(false).virgin().energy(d_crack) - law.curves(true).virgin().energy(d_crack);
  }
  return w;
}

namespace {

/// U(d; D) of the file comment per unit length (J/m), under the curve set of `damaged`.
double point_energy(const PlasticLaw& law, double d, double d_max, bool damaged, bool starts_damaged) {
  const PlasticCurveSet& curves = law.curves(damaged);
  if (d <= d_max) return curves.stored_energy(d, d_max);
  return curves.virgin().energy(d) - location_plastic_work(law, d_max, damaged, starts_damaged);
}

}  // namespace

double point_plastic_work(const PlasticLaw& law, double d, double d0, bool damaged0, double d1,
                          bool damaged1, bool starts_damaged) {
  if (d1 == d0 && damaged1 == damaged0) return 0.0;
  if (d > d1 && damaged1 == damaged0)  // both on the virgin curve past D: E_v(d) cancels
    return location_plastic_work(law, d1, damaged1, starts_damaged) -
           location_plastic_work(law, d0, damaged0, starts_damaged);
  return point_energy(law, d, d0, damaged0, starts_damaged) -
         point_energy(law, d, d1, damaged1, starts_damaged);
}

void PlasticWorkLedger::add_points(const Model& model, const State& state,
                                   const std::vector<const std::vector<PlasticPoint>*>& lists,
                                   std::size_t blocks) {
  block_work_.assign(blocks, 0.0);
  std::size_t points = 0;
  for (const auto* list : lists) points += list->size();
  if (points == 0) return;
  const int k = model.stations_per_segment;
  auto book = [&](const std::vector<PlasticPoint>& list) {
    for (const PlasticPoint& p : list) {
      const double d1 = p.at.d_max(state);
      const bool damaged1 = p.at.damaged(state);
      if (d1 == p.d_max && damaged1 == p.damaged) continue;  // the history did not move
      const bool starts_damaged = model.stems[model.segments.stem[p.at.lo / k]].starts_damaged;
      block_work_[static_cast<std::size_t>(p.block)] +=
          p.length * point_plastic_work(*p.law, p.deformation, p.d_max, p.damaged, d1, damaged1,
                                        starts_damaged);
    }
  };
  // Each list holds whole blocks, so threads taking whole lists write disjoint blocks.
  const int threads = points >= static_cast<std::size_t>(kParallelMinItems)
                          ? std::min<int>(omp_get_max_threads(), static_cast<int>(lists.size()))
                          : 1;
  parallel_region(threads, [&] {
    const auto n = static_cast<int>(lists.size());
    for (int l = omp_get_thread_num(); l < n; l += omp_get_num_threads()) book(*lists[l]);
  });
  double step = 0.0;
  for (double w : block_work_) step += w;
  total_ += step;
}

}  // namespace stemsim
