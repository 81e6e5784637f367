#include "contact/plastic_law.hpp"

#include <cmath>

#include "contact/damping.hpp"
#include "contact/input_blame.hpp"

namespace stemsim {

namespace {

bool has_location(const SourceRef& ref) { return !ref.file.empty() || !ref.key.empty(); }

/// The block's own SourceRef if the reader filled it, else the parent's with the sub-key.
SourceRef block_ref(const SourceRef& own, const SourceRef& parent, const std::string& sub) {
  return has_location(own) ? own : sub_ref(parent, sub);
}

}  // namespace

PlasticCurveSet make_plastic_curve_set(const PlasticSetSpec& set, const StemSection& section,
                                       const MaterialSpec& material, const SourceRef& where) {
  const SourceRef loading_ref = block_ref(set.loading.source, where, "loading");
  const SourceRef plasticity_ref = block_ref(set.plasticity.source, where, "plasticity");
  VirginCurve virgin = VirginCurve::from_loading(set.loading, section, material, loading_ref);
  PlasticCurveSet curves(std::move(virgin), set.plasticity, plasticity_ref);
  // A contact deforms at most by the stem's diameter (both walls flat).
  curves.keep_dissipative(section.outer_diameter);
  return curves;
}

PlasticLaw::PlasticLaw(const ContactSpec& spec, const StemSection& section,
                       const MaterialSpec& material)
    : intact_(make_plastic_curve_set(spec.intact, section, material, spec.source)),
      has_damage_(spec.has_damage),
      damping_(spec.damping) {
  check_damping(spec.damping, spec.source);
  if (!(spec.bending_factor > 0.0 && spec.bending_factor <= 1.0))
    refuse(spec.source, "damage.bending_factor", "a factor in (0, 1]",
           number_text(spec.bending_factor));
  bending_factor_ = spec.bending_factor;
  if (spec.has_damage) {
    if (!(spec.crack_deformation > 0.0) || !std::isfinite(spec.crack_deformation))
      refuse(spec.source, "damage.crack_deformation", "a deformation > 0 (m)",
             number_text(spec.crack_deformation));
    crack_deformation_ = spec.crack_deformation;
  }
  if (spec.damaged) {
    PlasticSetSpec damaged = *spec.damaged;
    // A damaged block without its own loading curve keeps the intact one.
    if (damaged.loading.form == LoadingSpec::Form::None) damaged.loading = spec.intact.loading;
    damaged_.emplace(
        make_plastic_curve_set(damaged, section, material, sub_ref(spec.source, "damaged")));
  }
}

}  // namespace stemsim
