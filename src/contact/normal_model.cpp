#include "contact/normal_model.hpp"

#include <array>
#include <cmath>
#include <string>

#include "contact/damping.hpp"
#include "contact/input_blame.hpp"

namespace stemsim {

namespace {

double point_stiffness(const ContactSpec& spec, const char* unit) {
  if (!(spec.k > 0.0) || !std::isfinite(spec.k))
    refuse(spec.source, "k", std::string("a stiffness > 0 (") + unit + ")", number_text(spec.k));
  return spec.k;
}

NormalLaw make_linear(const ContactSpec& spec, const StemSection&, const MaterialSpec&) {
  check_damping(spec.damping, spec.source);
  return LinearLaw(point_stiffness(spec, "N/m"), damping_ratio(spec.damping));
}

NormalLaw make_hertz(const ContactSpec& spec, const StemSection&, const MaterialSpec&) {
  check_damping(spec.damping, spec.source);
  const double k = point_stiffness(spec, "N/m^1.5");
  double e = 1.0;
  if (spec.damping.kind == DampingSpec::Kind::Restitution) e = spec.damping.value;
  if (spec.damping.kind == DampingSpec::Kind::Ratio) {
    // A ratio means the restitution a linear oscillator of that ratio would have.
    if (spec.damping.value >= 1.0)
      refuse(spec.source, "damping.ratio", "a damping ratio < 1 for the hertz model",
             number_text(spec.damping.value));
    e = restitution_from_damping_ratio(spec.damping.value);
  }
  return HertzLaw(k, e);
}

NormalLaw make_plastic(const ContactSpec& spec, const StemSection& section,
                       const MaterialSpec& material) {
  return PlasticLaw(spec, section, material);
}

constexpr std::array<NormalModelInfo, 3> kModels{{
    {"linear", "seed Eq. (1): F = k delta + gamma delta_dot, point law", false, 0, &make_linear},
    {"hertz", "seed Eq. (2): F = k delta^1.5 + gamma delta^0.5 delta_dot, point law", false, 0,
     &make_hertz},
    {"plastic",
     "data-based line law f(d) per length with plastic history and damage (physics.md 2)", true, 2,
     &make_plastic},
}};

}  // namespace

std::span<const NormalModelInfo> normal_models() { return kModels; }

const NormalModelInfo& find_normal_model(const ContactSpec& spec) {
  std::string known;
  for (const NormalModelInfo& m : kModels) {
    if (m.keyword == spec.model) return m;
    known += (known.empty() ? "" : ", ") + std::string(m.keyword);
  }
  refuse(spec.source, "model", "one of " + known, "'" + spec.model + "'");
}

NormalLaw make_normal_law(const ContactSpec& spec, const StemSection& section,
                          const MaterialSpec& material) {
  return find_normal_model(spec).make(spec, section, material);
}

}  // namespace stemsim
