// `materials.<name>` (interface.md): wall properties, joint behaviour and the per-partner
// contact and friction laws (the "material matrix" of physics.md §2, §3).
#include <fmt/format.h>

#include "core/input_error.hpp"
#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {

std::string partner_list(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// Contact and friction maps are keyed by a partner: a stem material or a link material.
void check_partner(const std::string& partner, const YamlValue& value, const ReadContext& ctx) {
  if (ctx.partner_names.count(partner)) return;
  throw InputError(
      value.file(), value.line(), value.key(),
      "a partner that is a material or a link material (" + partner_list(ctx.partner_names) + ")",
      fmt::format("'{}'", partner));
}

/// `mu` (Coulomb with a tangential spring) or `{mu, model: spring | werner_haff, gamma_t,
/// stiffness_ratio}` (physics.md §3); a `gamma_t` without a model means Werner–Haff.
FrictionSpec read_friction(const YamlValue& value) {
  FrictionSpec f;
  f.source = {value.file(), value.line(), value.key()};
  if (!value.is_map()) {
    f.mu = value.number(Range::non_negative());
    return f;
  }
  const YamlMap m = value.map();
  m.keys({"mu", "model", "gamma_t", "stiffness_ratio"});
  f.mu = m.number("mu", Range::non_negative());
  f.gamma_t = m.number_or("gamma_t", Range::non_negative(), 0.0);
  f.model = m.optional("gamma_t") ? FrictionSpec::Model::WernerHaff : FrictionSpec::Model::Spring;
  if (const auto model = m.optional("model")) {
    const std::string name = model->choice({"spring", "werner_haff"});
    f.model = name == "spring" ? FrictionSpec::Model::Spring : FrictionSpec::Model::WernerHaff;
  }
  f.stiffness_ratio = m.number_or("stiffness_ratio", Range::positive(), f.stiffness_ratio);
  return f;
}

bool uses_derived_loading(const ContactSpec& c) {
  if (c.model != "plastic") return false;
  if (c.intact.loading.form == LoadingSpec::Form::Derived) return true;
  return c.damaged && c.damaged->loading.form == LoadingSpec::Form::Derived;
}

}  // namespace

MaterialSpec read_material(const std::string& name, const YamlValue& value, ReadContext& ctx) {
  const YamlMap m = value.map();
  m.keys({"wall_density", "youngs_modulus", "shear_modulus", "yield_stress", "hoop_modulus",
          "joint_damping", "critical_moment", "buckled_bending_factor", "contact", "friction"});
  MaterialSpec mat;
  mat.name = name;
  mat.source = value.source();
  mat.wall_density = m.number("wall_density", Range::positive());
  mat.youngs_modulus = m.number("youngs_modulus", Range::positive());
  mat.shear_modulus = m.number_or("shear_modulus", Range::non_negative(), 0.0);
  mat.yield_stress = m.number_or("yield_stress", Range::non_negative(), 0.0);
  mat.hoop_modulus = m.number_or("hoop_modulus", Range::non_negative(), 0.0);
  mat.joint_damping_ratio = m.number_or("joint_damping", Range::non_negative(), 0.0);
  mat.critical_moment = m.number_or("critical_moment", Range::non_negative(), 0.0);
  mat.buckled_bending_factor =
      m.number_or("buckled_bending_factor", Range::closed(0.0, 1.0), mat.buckled_bending_factor);

  const auto found = ctx.smallest_diameter.find(name);
  const double smallest_diameter = found == ctx.smallest_diameter.end() ? 0.0 : found->second;
  if (const auto contact = m.optional("contact")) {
    for (const auto& [partner, entry] : contact->map().entries()) {
      check_partner(partner, entry, ctx);
      ContactSpec c = read_contact(entry, ctx, smallest_diameter);
      if (uses_derived_loading(c) && mat.yield_stress <= 0.0)
        throw InputError(c.source.file, c.source.line, c.source.key,
                         fmt::format("a loading: block (or a yield_stress on material '{}' to "
                                     "derive the curve from ring theory)",
                                     name),
                         "neither");
      mat.contact.emplace(partner, std::move(c));
    }
  }
  if (const auto friction = m.optional("friction")) {
    for (const auto& [partner, entry] : friction->map().entries()) {
      check_partner(partner, entry, ctx);
      mat.friction.emplace(partner, read_friction(entry));
    }
  }
  return mat;
}

}  // namespace stemsim
