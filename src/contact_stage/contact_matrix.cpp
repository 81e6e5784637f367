#include "contact_stage/contact_matrix.hpp"

#include <cstdint>
#include <random>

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

namespace {

/// The spec with its distribution-valued parameters drawn for one stem and partner: a
/// generator of its own per (seed, stem, partner), so the draws do not depend on other
/// sampling (stem geometry) or on the order stems are compiled in.
ContactSpec drawn_for_stem(const ContactSpec& spec, std::uint64_t seed, std::size_t stem,
                           std::size_t partner) {
  ContactSpec out = spec;
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stem), static_cast<std::uint32_t>(partner),
                    0x636f6e74u /* "cont" */};
  std::mt19937_64 rng(seq);
  using F = SampledContactParameter::Field;
  for (const SampledContactParameter& p : spec.sampled) {
    const double v = p.distribution.sample(rng);
    if (p.field == F::CrackDeformation) {
      out.crack_deformation = v;
      continue;
    }
    const bool loading = p.field == F::K_e || p.field == F::F_y || p.field == F::K_p ||
                         p.field == F::D_touch || p.field == F::K_d;
    auto set_in = [&](PlasticSetSpec& set) {
      CurveSpec& c = set.loading.curve;
      PlasticitySpec& pl = set.plasticity;
      switch (p.field) {
        case F::K_e: c.k_e = v; break;
        case F::F_y: c.f_y = v; break;
        case F::K_p: c.k_p = v; break;
        case F::D_touch: c.d_touch = v; break;
        case F::K_d: c.k_d = v; break;
        case F::ElasticLimit: pl.elastic_limit = v; break;
        case F::LambdaP: pl.lambda_p = v; break;
        case F::UnloadExponent: pl.unload_exponent = v; break;
        case F::CrackDeformation: break;
      }
    };
    if (p.damaged_set) {
      if (out.damaged) set_in(*out.damaged);
      continue;
    }
    set_in(out.intact);
    // A damaged set that inherits this block from the intact one inherits the draw too.
    const bool inherits = loading ? !spec.damaged_own_loading : !spec.damaged_own_plasticity;
    if (out.damaged && inherits) set_in(*out.damaged);
  }
  return out;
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
      // Parameters drawn per stem make every stem's law its own (no sharing by section).
      const bool drawn = !it->second.sampled.empty();
      const auto key = std::make_tuple(stem.material, static_cast<int>(p),
                                       drawn ? static_cast<double>(s) : section.outer_diameter,
                                       drawn ? -1.0 : section.wall_thickness);
      auto cached = cache.find(key);
      if (cached == cache.end()) {
        const ContactSpec spec = drawn ? drawn_for_stem(it->second, model.seed, s, p) : it->second;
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

template <class Stiffness>
std::vector<double> ContactMatrix::per_segment(const Model& model, Stiffness stiffness,
                                               bool with_end_law) const {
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
        worst = std::max(worst, std::visit([&](const auto& l) { return stiffness(l, R, length); }, *pl.law));
      }
      // A free end's end-contact law (contact/end_bearing.hpp), wherever any law acts.
      if (with_end_law && worst > 0.0 && model.segments.free_ends[seg] != 0)
        worst = std::max(worst, model.segments.end_stiffness[seg]);
      k[seg] = worst;
    }
  }
  return k;
}

std::vector<double> ContactMatrix::max_contact_stiffness(const Model& model) const {
  // Tangent stiffness up to full flattening (d = R), over a contact along the whole segment;
  // point laws at an overlap of R / 2.
  return per_segment(model, [](const auto& law, double R, double length) -> double {
    using L = std::decay_t<decltype(law)>;
    if constexpr (std::is_same_v<L, PlasticLaw>) {
      return std::max(law.curves(false).max_slope(R), law.curves(true).max_slope(R)) * length;
    } else {
      return law.slope(0.5 * R);
    }
  });
}

std::vector<double> ContactMatrix::touch_stiffness(const Model& model) const {
  return per_segment(model, [](const auto& law, double R, double length) -> double {
    using L = std::decay_t<decltype(law)>;
    if constexpr (std::is_same_v<L, PlasticLaw>) {
      return std::max(law.curves(false).virgin().max_slope(0.1 * R),
                      law.curves(true).virgin().max_slope(0.1 * R)) * length;
    } else {
      return law.slope(0.1 * R);
    }
  }, /*with_end_law=*/false);
}

}  // namespace stemsim
