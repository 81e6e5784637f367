#pragma once
// Normal contact models chosen by keyword from one registration table (style.md, after LAMMPS
// gran_sub_mod_register). Each entry says what kind of law it is and how much history it
// keeps per stem location; the lead compiles the material matrix from it. Adding a model =
// one row in normal_model.cpp plus its class in the NormalLaw variant.
#include <span>
#include <string_view>
#include <variant>

#include "contact/plastic_law.hpp"
#include "contact/point_laws.hpp"
#include "contact/stem_section.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

/// The built law. std::visit once per contact pair, not per quadrature point.
using NormalLaw = std::variant<LinearLaw, HertzLaw, PlasticLaw>;

struct NormalModelInfo {
  std::string_view keyword;      // ContactSpec.model
  std::string_view description;  // one line for --help / check
  /// true: force per unit length f(d) integrated along the segment axis (plastic);
  /// false: a point law on the overlap delta (linear, hertz).
  bool is_line_law;
  /// doubles kept per stem location (plastic: d_max and the damaged flag), 0 = none.
  int history_size;
  /// Builds and validates (InputError naming file/line/key).
  NormalLaw (*make)(const ContactSpec&, const StemSection&, const MaterialSpec&);
};

/// All registered models, in table order.
std::span<const NormalModelInfo> normal_models();

/// The entry for spec.model; unknown keyword -> InputError at spec.source, key
/// "<source key>.model", listing the known keywords.
const NormalModelInfo& find_normal_model(const ContactSpec& spec);

/// find_normal_model(spec).make(spec, section, material).
NormalLaw make_normal_law(const ContactSpec& spec, const StemSection& section,
                          const MaterialSpec& material);

}  // namespace stemsim
