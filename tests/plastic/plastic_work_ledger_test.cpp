// The energy balance can fail (issue 10 item 5; physics.md §5): the plastic-work ledger books
// the work from the law's curves at the quadrature points, not from the forces, so a law
// whose forces disagree with its curves leaves the balance open.
//
// Rig: the contact part of a step on two crossed straws (tests/plastic/data/two-stems.yaml,
// shipped wheat-wheat law, 32 history nodes per segment), no damping, no friction, pressed
// through a load-unload-reload-unload path until they are apart: the press's work,
// integral F d(delta) over the steps (trapezoid, computed here), is then all dissipated and
// must equal the ledger's total. The test double is a contact law with every force 10 % too
// high (the curve's k_e, f_y, k_p and k_d times 1.1) driving the forces while the ledger reads
// the shipped law's curves: the press then does 10 % more work than the ledger books.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "contact_stage/axis_quadrature.hpp"
#include "contact_stage/contact_evaluation.hpp"
#include "contact_stage/plastic_work_ledger.hpp"
#include "plastic_fixture.hpp"

namespace stemsim {
namespace {

constexpr double kPi = std::numbers::pi;

/// The shipped law with every force times `factor` (the same knee: k_e and f_y scale alike).
PlasticLaw scaled_law(const Scenario& sc, double factor) {
  const MaterialSpec& m = sc.materials.at("wheat");
  ContactSpec spec = m.contact.at("wheat");
  CurveSpec& c = spec.intact.loading.curve;
  EXPECT_EQ(spec.intact.loading.form, LoadingSpec::Form::Curve);
  c.k_e *= factor;
  c.f_y *= factor;
  c.k_p *= factor;
  c.k_d *= factor;
  const StemGroupSpec& g = sc.stems.at(0);
  return PlasticLaw(spec, StemSection{g.outer_diameter.nominal(), g.wall_thickness.nominal()}, m);
}

class CrossedPairLedger {
 public:
  /// Forces from the shipped law times `force_factor`, the ledger on the shipped law.
  explicit CrossedPairLedger(double force_factor)
      : scenario_(test::load_scenario("tests/plastic/data/two-stems.yaml",
                                      {"simulation.history_stations=32"})),
        built_(build_scenario(scenario_)),
        curves_law_(test::scenario_law(scenario_, "wheat", "wheat")),
        q_(std::make_unique<AxisQuadrature>()) {
    forces_law_.law = std::make_shared<const NormalLaw>(scaled_law(scenario_, force_factor));
    forces_law_.is_line_law = true;
    forces_law_.crack_deformation = std::get<PlasticLaw>(*forces_law_.law).crack_deformation();
  }

  /// Stem 1 at angle phi over stem 0 with overlap delta: the z force on stem 1 (N); the
  /// history raised and the ledger's work booked, as the contact stage does.
  double press(double phi, double delta) {
    const Model& m = *built_.model;
    State& s = built_.state;
    const double reach = scenario_.stems[0].outer_diameter.nominal();  // R_a + R_b
    place(0, Vec3::Zero(), Vec3::UnitX());
    place(1, Vec3(0, 0, reach - delta), Vec3(std::cos(phi), std::sin(phi), 0.0));
    compute_segment_axes(m, s, axes_);
    ContactLaws laws;
    laws.a = laws.b = &forces_law_;
    laws.partner_of_a = laws.partner_of_b = 0;
    double force_z = 0.0;
    const StemInfo& lower = m.stems[0];
    const StemInfo& upper = m.stems[1];
    for (int a = lower.first_segment; a < lower.first_segment + lower.segment_count; ++a) {
      for (int b = upper.first_segment; b < upper.first_segment + upper.segment_count; ++b) {
        stem_pair_quadrature(m, axes_, a, b, *q_);
        if (q_->count == 0) continue;
        PartnerMotion partner;
        partner.reference = s.position[b];
        partner.mass = m.segments.mass[b];
        ContactResult r;
        evaluate_contact(m, s, a, partner, laws, *q_, 0.0, nullptr, r, writes_);
        force_z += r.force_b.z();
      }
    }
    for (PlasticPoint& p : writes_.points) p.law = &curves_law_;  // the ledger reads the curves
    apply_history(writes_.candidates, s);
    ledger_.add_points(m, s, {&writes_.points}, 1);
    writes_.clear();
    return force_z;
  }
  double booked() const { return ledger_.total(); }  // J

 private:
  void place(int stem, const Vec3& centre, const Vec3& direction) {
    const Model& m = *built_.model;
    const StemInfo& info = m.stems.at(stem);
    const Quat turn = Quat::FromTwoVectors(Vec3::UnitX(), direction);
    const double l = info.length / info.segment_count;
    for (int i = 0; i < info.segment_count; ++i) {
      const int s = info.first_segment + i;
      built_.state.position[s] = centre + ((i + 0.5) * l - 0.5 * info.length) * direction;
      built_.state.orientation[s] = turn;
    }
  }

  Scenario scenario_;
  BuiltScenario built_;
  PlasticLaw curves_law_;
  PairLaw forces_law_;
  std::unique_ptr<AxisQuadrature> q_;
  std::vector<SegmentAxis> axes_;
  HistoryWrites writes_;
  PlasticWorkLedger ledger_;
};

/// The press's work (J) over a load 0.3 mm, unload 0.1 mm, reload 0.4 mm, unload to apart
/// path, and the ledger's total.
struct CycleWork {
  double press = 0.0, booked = 0.0;
};
CycleWork press_cycle(double force_factor, double phi) {
  CrossedPairLedger pair(force_factor);
  const std::vector<double> turns = {0.0, 3.0e-4, 1.0e-4, 4.0e-4, 0.0};
  const int per_leg = 60;
  CycleWork w;
  double previous_force = 0.0, previous_delta = 0.0;
  for (std::size_t leg = 0; leg + 1 < turns.size(); ++leg) {
    for (int i = 1; i <= per_leg; ++i) {
      const double delta = turns[leg] + (turns[leg + 1] - turns[leg]) * i / per_leg;
      const double force = pair.press(phi, delta);
      w.press += 0.5 * (force + previous_force) * (delta - previous_delta);
      previous_force = force;
      previous_delta = delta;
    }
  }
  w.booked = pair.booked();
  return w;
}

TEST(PlasticWorkLedger, ALawWhoseForcesAreTenPercentTooHighLeavesTheBalanceOpen) {
  for (const double phi_deg : {90.0, 30.0}) {
    SCOPED_TRACE("phi = " + std::to_string(phi_deg) + " deg");
    const CycleWork right = press_cycle(1.0, phi_deg * kPi / 180.0);
    const CycleWork wrong = press_cycle(1.1, phi_deg * kPi / 180.0);
    const double right_error = std::abs(right.press - right.booked) / right.press;
    const double wrong_error = std::abs(wrong.press - wrong.booked) / wrong.press;
    std::printf("[measured] phi %.0f: right law: press %.6g J, ledger %.6g J (error %.5f); forces "
                "10 %% too high: press %.6g J, ledger %.6g J (error %.4f)\n",
                phi_deg, right.press, right.booked, right_error, wrong.press, wrong.booked, wrong_error);
    ASSERT_GT(right.press, 0.0);
    // The right law closes (measured 3e-4 and 1e-4); the double's press does 1.1 times that
    // work while the ledger books the right law's: about 0.1 / 1.1 = 0.091.
    EXPECT_LT(right_error, 0.005);
    EXPECT_GT(wrong_error, 0.05);
  }
}

}  // namespace
}  // namespace stemsim
