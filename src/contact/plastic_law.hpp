#pragma once
// The data-based plastic contact law with damage (physics.md §2): an intact and a damaged
// PlasticCurveSet, the crack deformation that switches a stem location to damaged, and the
// bending factor its joints get once damaged. Built per stem section (D, t), because the
// derived defaults and d_touch depend on it. History (d_max, damaged) lives with the stem, not
// here: the solver passes it in.
#include <limits>
#include <optional>

#include "contact/plastic_curve_set.hpp"
#include "contact/stem_section.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

class PlasticLaw {
 public:
  /// Validates everything and throws InputError naming file/line/key (the ContactSpec's
  /// source, or the loading/plasticity block's own source when it has one). Keys, relative to
  /// ContactSpec.source.key: "loading.<form>.<field>", "plasticity.<field>",
  /// "damage.crack_deformation" (> 0 when has_damage), "damage.bending_factor" (in (0, 1]),
  /// "damaged.loading...", "damaged.plasticity..." for the damaged set.
  PlasticLaw(const ContactSpec& spec, const StemSection& section, const MaterialSpec& material);

  /// The curve set of an intact or a damaged location. Without its own damaged set, both
  /// return the same object (so series_split's fast path applies).
  const PlasticCurveSet& curves(bool damaged) const {
    return damaged && damaged_ ? *damaged_ : intact_;
  }
  bool has_damage() const { return has_damage_; }
  bool has_own_damaged_set() const { return damaged_.has_value(); }
  /// m; +infinity without damage.
  double crack_deformation() const { return crack_deformation_; }
  /// Multiplies the joint bending stiffness at a damaged location, in (0, 1].
  double bending_factor() const { return bending_factor_; }
  /// True once the largest deformation passes the crack deformation.
  bool cracks(double d_max) const { return has_damage_ && d_max > crack_deformation_; }
  const DampingSpec& damping() const { return damping_; }

 private:
  PlasticCurveSet intact_;
  std::optional<PlasticCurveSet> damaged_;
  bool has_damage_ = false;
  double crack_deformation_ = std::numeric_limits<double>::infinity();  // m
  double bending_factor_ = 1.0;
  DampingSpec damping_;
};

/// The curve set for one PlasticSetSpec (used by PlasticLaw; `where` = the block's SourceRef,
/// e.g. ContactSpec.source, or that with key "...damaged").
PlasticCurveSet make_plastic_curve_set(const PlasticSetSpec& set, const StemSection& section,
                                       const MaterialSpec& material, const SourceRef& where);

}  // namespace stemsim
