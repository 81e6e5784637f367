#pragma once
// The material matrix of contact laws (physics.md §2 "separate laws per material pair"):
// for every stem and every partner (a stem material or a machine-link material) the compiled
// normal law and the friction parameters. Laws that depend on the stem section (derived
// curves, d_touch checks) are compiled per distinct section and shared.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "contact/normal_model.hpp"
#include "scenario/scenario.hpp"
#include "model/model.hpp"

namespace stemsim {

struct PairLaw {
  std::shared_ptr<const NormalLaw> law;  // null: no contact law for this pair
  bool is_line_law = false;
  double damping_ratio = 0.0;  // of the normal damping (from restitution or ratio)
  double mu = 0.0;             // Coulomb friction coefficient
  FrictionSpec::Model friction_model = FrictionSpec::Model::Spring;
  double gamma_t = 0.0;        // N s/m, Werner–Haff viscous coefficient (0 = automatic)
  double stiffness_ratio = 2.0 / 7.0;  // Cundall–Strack spring: k_t / k_n
  double crack_deformation = 0.0;  // m, +inf without damage
};

class ContactMatrix {
 public:
  /// Partners: stem materials first (indexed like Model::materials), then link materials.
  /// Throws InputError naming the scenario key when a needed law is missing or invalid.
  ContactMatrix(const Scenario& scenario, const Model& model,
                const std::vector<std::string>& link_materials);

  int partner_count() const { return static_cast<int>(partner_names_.size()); }
  int partner_index(const std::string& name) const;  // -1 if unknown
  const std::string& partner_name(int p) const { return partner_names_[p]; }

  /// Law of stem `stem` against partner `p` (a null law means the pair does not interact).
  const PairLaw& law(int stem, int partner) const {
    return laws_[static_cast<std::size_t>(stem) * partner_names_.size() + partner];
  }
  /// Largest tangent stiffness (N/m) a contact can reach on each segment (time step).
  std::vector<double> max_contact_stiffness(const Model& model) const;
  /// Largest tangent stiffness (N/m) a contact that begins now can have on each segment within
  /// its first tenth of a radius of overlap, over the whole segment (a stem landing flat on a
  /// plate): what an adaptive step allows for a contact it has not seen yet. The transverse
  /// laws only: a free end's end-contact law acts at one point along its own direction, and
  /// the adaptive step bounds it on its own (stable_time_step.hpp, end_contact_lambda).
  std::vector<double> touch_stiffness(const Model& model) const;

 private:
  /// Per segment, the largest of `stiffness(law, R, length)` over the partners with a law,
  /// raised to the free-end law's stiffness where the segment has a free end and
  /// `with_end_law`.
  template <class Stiffness>
  std::vector<double> per_segment(const Model& model, Stiffness stiffness, bool with_end_law = true) const;

  std::vector<std::string> partner_names_;
  std::vector<PairLaw> laws_;  // stems x partners
};

}  // namespace stemsim
