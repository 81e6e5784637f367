#include "contact_stage/contact_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "contact/damping.hpp"
#include "core/input_error.hpp"

namespace stemsim {

namespace {

/// The solver never lets the normal force pull (physics.md §2), which raises the restitution
/// of a given damping ratio: use the ratio that restitutes the user's e under that clamp.
double law_damping_ratio(const ContactSpec& spec) {
  if (spec.damping.kind == DampingSpec::Kind::Restitution) {
    return damping_ratio_from_restitution_no_attraction(spec.damping.value);
  }
  return damping_ratio(spec.damping);
}

}  // namespace

int ContactMatrix::partner_index(const std::string& name) const {
  const auto it = std::find(partner_names_.begin(), partner_names_.end(), name);
  return it == partner_names_.end() ? -1 : static_cast<int>(it - partner_names_.begin());
}

namespace {

bool same_friction(const FrictionSpec& x, const FrictionSpec& y) {
  return x.mu == y.mu && x.model == y.model && x.gamma_t == y.gamma_t &&
         x.stiffness_ratio == y.stiffness_ratio;
}

/// Friction of a material pair (physics.md §3: one entry per pair, symmetric): the material's
/// entry for the partner, or the partner material's entry for it; both given and different
/// is an InputError naming both keys.
const FrictionSpec* pair_friction(const Scenario& sc, const Model& model, int material,
                                  const std::string& partner) {
  const MaterialSpec& mat = model.materials[material].spec;
  const auto own = mat.friction.find(partner);
  const FrictionSpec* mine = own != mat.friction.end() ? &own->second : nullptr;
  const FrictionSpec* theirs = nullptr;
  for (const MaterialInfo& other : model.materials) {
    if (other.spec.name != partner) continue;
    const auto it = other.spec.friction.find(mat.name);
    if (it != other.spec.friction.end()) theirs = &it->second;
  }
  if (mine && theirs && !same_friction(*mine, *theirs)) {
    const std::string key = "materials." + mat.name + ".friction." + partner;
    const std::string other_key = "materials." + partner + ".friction." + mat.name;
    const int line = mine->source.line > 0 ? mine->source.line : sc.line_of(key);
    throw InputError(mine->source.file.empty() ? sc.file : mine->source.file, line, key,
                     "the same friction as " + other_key + " (line " +
                         std::to_string(theirs->source.line > 0 ? theirs->source.line
                                                                : sc.line_of(other_key)) +
                         "): friction belongs to the material pair",
                     "a different entry");
  }
  return mine ? mine : theirs;
}

}  // namespace

ContactMatrix::ContactMatrix(const Scenario& sc, const Model& model,
                             const std::vector<std::string>& link_materials) {
  for (const MaterialInfo& m : model.materials) partner_names_.push_back(m.spec.name);
  std::vector<bool> is_link_partner(partner_names_.size(), false);
  for (const std::string& lm : link_materials) {
    const int existing = partner_index(lm);
    if (existing < 0) {
      partner_names_.push_back(lm);
      is_link_partner.push_back(true);
    } else {
      is_link_partner[existing] = true;
    }
  }
  const std::size_t partners = partner_names_.size();
  laws_.assign(model.stems.size() * partners, PairLaw{});

  // Compiled laws shared by stems of equal section: (material, partner, D, t) -> law.
  std::map<std::tuple<int, int, double, double>, PairLaw> cache;
  for (std::size_t s = 0; s < model.stems.size(); ++s) {
    const StemInfo& stem = model.stems[s];
    const MaterialSpec& mat = model.materials[stem.material].spec;
    const int seg = stem.first_segment;
    const StemSection section{2.0 * model.segments.radius[seg], model.segments.wall[seg]};
    for (std::size_t p = 0; p < partners; ++p) {
      const std::string& partner = partner_names_[p];
      const auto it = mat.contact.find(partner);
      if (it == mat.contact.end()) {
        if (is_link_partner[p]) {
          const std::string key = "materials." + mat.name + ".contact";
          throw InputError(mat.source.file.empty() ? sc.file : mat.source.file,
                           sc.line_of(key) > 0 ? sc.line_of(key) : mat.source.line, key,
                           "a contact law for the machine-link material '" + partner + "'",
                           "none");
        }
        continue;  // no stem-stem law for this pair: those stems do not interact
      }
      const auto key = std::make_tuple(stem.material, static_cast<int>(p), section.outer_diameter,
                                       section.wall_thickness);
      auto cached = cache.find(key);
      if (cached == cache.end()) {
        const ContactSpec& spec = it->second;
        PairLaw pl;
        pl.law = std::make_shared<const NormalLaw>(make_normal_law(spec, section, mat));
        pl.is_line_law = find_normal_model(spec).is_line_law;
        pl.damping_ratio = law_damping_ratio(spec);
        if (const FrictionSpec* f = pair_friction(sc, model, stem.material, partner)) {
          pl.mu = f->mu;
          pl.friction_model = f->model;
          pl.gamma_t = f->gamma_t;
          pl.stiffness_ratio = f->stiffness_ratio;
        }
        pl.crack_deformation = std::numeric_limits<double>::infinity();
        if (const auto* plastic = std::get_if<PlasticLaw>(pl.law.get())) {
          pl.crack_deformation = plastic->crack_deformation();
        }
        cached = cache.emplace(key, pl).first;
      }
      laws_[s * partners + p] = cached->second;
    }
  }
}

std::vector<double> ContactMatrix::max_contact_stiffness(const Model& model) const {
  std::vector<double> k(model.segments.size(), 0.0);
  for (std::size_t s = 0; s < model.stems.size(); ++s) {
    const StemInfo& stem = model.stems[s];
    for (int i = 0; i < stem.segment_count; ++i) {
      const int seg = stem.first_segment + i;
      const double R = model.segments.radius[seg];
      const double length = 2.0 * model.segments.half_length[seg];
      double worst = 0.0;
      for (std::size_t p = 0; p < partner_names_.size(); ++p) {
        const PairLaw& pl = law(static_cast<int>(s), static_cast<int>(p));
        if (!pl.law) continue;
        // Tangent stiffness up to full flattening (d = R), over a contact along the whole
        // segment; point laws at an overlap of R / 2.
        const double stiffness = std::visit(
            [&](const auto& law) -> double {
              using L = std::decay_t<decltype(law)>;
              if constexpr (std::is_same_v<L, PlasticLaw>) {
                return std::max(law.curves(false).max_slope(R), law.curves(true).max_slope(R)) *
                       length;
              } else {
                return law.slope(0.5 * R);
              }
            },
            *pl.law);
        worst = std::max(worst, stiffness);
      }
      k[seg] = worst;
    }
  }
  return k;
}

}  // namespace stemsim
