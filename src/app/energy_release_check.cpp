#include "app/energy_release_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <tuple>
#include <variant>

#include "contact/plastic_law.hpp"
#include "contact_stage/contact_matrix.hpp"

namespace stemsim {

std::vector<std::string> energy_release_warnings(const Model& model, const State& state) {
  std::vector<std::string> out;
  if (!model.contacts) return out;
  const ContactMatrix& matrix = *model.contacts;
  struct Found {
    double onset = 0.0;  // m
    double worst = 0.0;  // m, largest d_max past the onset
    long count = 0;
  };
  std::map<const PlasticCurveSet*, double> onset_of;  // m, +inf if none up to the diameter
  std::map<std::tuple<int, int, bool>, Found> found;  // (material, partner, damaged set)
  const int k = model.stations_per_segment;
  for (std::size_t station = 0; station < state.d_max.size(); ++station) {
    const double d_max = state.d_max[station];
    const int partner = state.d_max_partner[station];
    if (!(d_max > 0.0) || partner < 0) continue;
    const auto segment = station / static_cast<std::size_t>(k);
    const int stem = model.segments.stem[segment];
    const auto* law = std::get_if<PlasticLaw>(matrix.law(stem, partner).law.get());
    if (law == nullptr) continue;
    const bool damaged = state.damaged[station] != 0;
    const PlasticCurveSet& curves = law->curves(damaged);
    const bool own_damaged_set = damaged && law->has_own_damaged_set();
    auto it = onset_of.find(&curves);
    if (it == onset_of.end())
      it = onset_of.emplace(&curves, curves.energy_release_onset(2.0 * model.segments.radius[segment])).first;
    if (!(d_max >= it->second)) continue;
    Found& f = found[{model.stems[stem].material, partner, own_damaged_set}];
    f.onset = it->second;
    f.worst = std::max(f.worst, d_max);
    ++f.count;
  }
  for (const auto& [key, f] : found) {
    const auto& [material, partner, damaged_set] = key;
    out.push_back(fmt::format(
        "materials.{}.contact.{}{}: {} stem location(s) were loaded to d_max up to {:.3g} mm, past "
        "{:.3g} mm where this law's unloading branch returns more energy than the loading put in "
        "(the virgin curve rises too steeply for the residual deformation d_p); the plastic work "
        "reported there is too low. Raise plasticity.lambda_p or give plasticity.table_d_p so "
        "that d_max - d_p shrinks where the curve stiffens",
        model.materials[material].spec.name, matrix.partner_name(partner),
        damaged_set ? ".damaged" : "", f.count, f.worst * 1e3, f.onset * 1e3));
  }
  return out;
}

}  // namespace stemsim
