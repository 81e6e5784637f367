#include "contact/virgin_curve.hpp"

#include <algorithm>

#include <cmath>
#include <limits>
#include <string>

#include "contact/input_blame.hpp"

namespace stemsim {

namespace {

void check_finite(const std::vector<double>& v, const SourceRef& where, const std::string& key) {
  for (double x : v)
    if (!std::isfinite(x)) refuse(where, key, "finite numbers", number_text(x));
}

}  // namespace

VirginCurve::VirginCurve(PiecewiseCubic shape) : shape_(std::move(shape)) {
  // Leading pieces that are identically zero (zero data gives zero PCHIP slopes).
  zero_force_end_ = shape_.value(0.0) > 0.0 ? -1.0 : 0.0;
  for (const auto& p : shape_.pieces()) {
    if (p.a != 0.0 || p.b != 0.0 || p.c != 0.0 || p.e != 0.0) break;
    zero_force_end_ = p.x0 + p.h;
  }
  if (zero_force_end_ >= shape_.last_x() && shape_.end_slope() == 0.0 && shape_.end_value() == 0.0)
    zero_force_end_ = std::numeric_limits<double>::infinity();
}

VirginCurve VirginCurve::from_table(const std::vector<double>& deformation,
                                    const std::vector<double>& force_per_length,
                                    const SourceRef& where) {
  const std::string kd = "deformation", kf = "force_per_length";
  check_finite(deformation, where, kd);
  check_finite(force_per_length, where, kf);
  if (deformation.size() != force_per_length.size())
    refuse(where, kf, "as many values as " + kd + " (" + std::to_string(deformation.size()) + ")",
           std::to_string(force_per_length.size()));
  if (deformation.size() < 2)
    refuse(where, kd, "at least 2 points", std::to_string(deformation.size()));
  if (deformation.front() < 0.0)
    refuse(where, kd, "values >= 0 (m)", number_text(deformation.front()));
  for (std::size_t i = 1; i < deformation.size(); ++i)
    if (!(deformation[i] > deformation[i - 1]))
      refuse(where, kd, "strictly increasing values",
             number_text(deformation[i]) + " after " + number_text(deformation[i - 1]));
  if (force_per_length.front() < 0.0)
    refuse(where, kf, "values >= 0 (N/m)", number_text(force_per_length.front()));
  for (std::size_t i = 1; i < force_per_length.size(); ++i)
    if (force_per_length[i] < force_per_length[i - 1])
      refuse(where, kf, "non-decreasing values (a monotone loading curve)",
             number_text(force_per_length[i]) + " after " + number_text(force_per_length[i - 1]));

  if (deformation.front() > 0.0) {
    std::vector<double> d{0.0}, f{0.0};
    d.insert(d.end(), deformation.begin(), deformation.end());
    f.insert(f.end(), force_per_length.begin(), force_per_length.end());
    return VirginCurve(PiecewiseCubic::pchip(d, f, /*linear_first_piece=*/true));
  }
  return VirginCurve(PiecewiseCubic::pchip(deformation, force_per_length));
}

VirginCurve VirginCurve::from_plate_test(const std::vector<double>& gap_reduction,
                                         const std::vector<double>& force, double sample_length,
                                         const SourceRef& where) {
  if (!(sample_length > 0.0) || !std::isfinite(sample_length))
    refuse(where, "sample_length", "a length > 0 (m)", number_text(sample_length));
  check_finite(gap_reduction, where, "gap_reduction");
  check_finite(force, where, "force");
  if (gap_reduction.size() != force.size())
    refuse(where, "force",
           "as many values as gap_reduction (" + std::to_string(gap_reduction.size()) + ")",
           std::to_string(force.size()));
  // Validate in the measured quantities so messages name the user's keys.
  if (gap_reduction.size() < 2)
    refuse(where, "gap_reduction", "at least 2 points", std::to_string(gap_reduction.size()));
  if (gap_reduction.front() < 0.0)
    refuse(where, "gap_reduction", "values >= 0 (m)", number_text(gap_reduction.front()));
  for (std::size_t i = 1; i < gap_reduction.size(); ++i)
    if (!(gap_reduction[i] > gap_reduction[i - 1]))
      refuse(where, "gap_reduction", "strictly increasing values",
             number_text(gap_reduction[i]) + " after " + number_text(gap_reduction[i - 1]));
  if (force.front() < 0.0) refuse(where, "force", "values >= 0 (N)", number_text(force.front()));
  for (std::size_t i = 1; i < force.size(); ++i)
    if (force[i] < force[i - 1])
      refuse(where, "force", "non-decreasing values (a monotone loading curve)",
             number_text(force[i]) + " after " + number_text(force[i - 1]));
  // physics.md §2: per contact f(d) = F(2 d) / L_s.
  std::vector<double> d(gap_reduction.size()), f(force.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    d[i] = 0.5 * gap_reduction[i];
    f[i] = force[i] / sample_length;
  }
  return from_table(d, f, where);
}

VirginCurve VirginCurve::from_curve(const CurveSpec& c, const SourceRef& where) {
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) refuse(where, key, "a value > 0", number_text(v));
  };
  auto non_negative = [&](double v, const char* key) {
    if (!(v >= 0.0) || !std::isfinite(v)) refuse(where, key, "a value >= 0", number_text(v));
  };
  positive(c.k_e, "k_e");
  positive(c.f_y, "f_y");
  non_negative(c.k_p, "k_p");
  positive(c.d_touch, "d_touch");
  non_negative(c.k_d, "k_d");

  // Knots of the rounded-corner curve (see the header): value and both end slopes per piece.
  std::vector<double> x{0.0}, y{0.0}, s0, s1;
  auto line_to = [&](double x_next, double s) {  // straight piece of slope s
    if (x_next <= x.back()) return;
    y.push_back(y.back() + s * (x_next - x.back()));
    x.push_back(x_next);
    s0.push_back(s);
    s1.push_back(s);
  };
  auto blend = [&](double corner, double w, double s_in, double s_out) {  // quadratic corner
    line_to(corner - w, s_in);
    y.push_back(y.back() + (s_in + s_out) * w);
    x.push_back(corner + w);
    s0.push_back(s_in);
    s1.push_back(s_out);
  };
  const double d_y = c.f_y / c.k_e;  // m, end of the elastic line
  if (d_y < c.d_touch) {
    const double w_y = 0.2 * std::min(d_y, c.d_touch - d_y);
    const double w_t = 0.2 * (c.d_touch - d_y);
    blend(d_y, w_y, c.k_e, c.k_p);
    blend(c.d_touch, w_t, c.k_p, c.k_d);
  } else {
    blend(c.d_touch, 0.2 * c.d_touch, c.k_e, c.k_d);
  }
  return VirginCurve(PiecewiseCubic::hermite(x, y, s0, s1));
}

CurveSpec VirginCurve::derived_curve(const CurveSpec& overrides, const StemSection& section,
                                     const MaterialSpec& material, const SourceRef& where) {
  const double D = section.outer_diameter, t = section.wall_thickness;
  if (!(D > 0.0)) refuse(where, "outer_diameter", "a diameter > 0 (m)", number_text(D));
  if (!(t > 0.0) || t > 0.5 * D)
    refuse(where, "wall_thickness", "0 < t <= D/2 = " + number_text(0.5 * D) + " (m)",
           number_text(t));
  const double E_hoop =
      material.hoop_modulus > 0.0 ? material.hoop_modulus : material.youngs_modulus;  // Pa
  if (!(E_hoop > 0.0))
    refuse(material.source, "youngs_modulus",
           "a modulus > 0 (Pa) to derive the contact curve from ring theory",
           number_text(material.youngs_modulus));
  const double sigma_y =
      material.yield_stress > 0.0 ? material.yield_stress : kDefaultYieldRatio * E_hoop;  // Pa
  const double R = 0.5 * D;                                                               // m
  const double tr = t / R;
  CurveSpec c;
  c.k_e = 1.12 * E_hoop * tr * tr * tr;  // N/m^2, physics.md §2 thin ring
  c.f_y = sigma_y * t * t / R;           // N/m, four-hinge collapse
  c.k_p = kPlateauRatio * c.k_e;
  c.d_touch = 0.5 * (D - 2.0 * t);
  c.k_d = kDensificationRatio * c.k_e;
  if (overrides.k_e > 0.0) c.k_e = overrides.k_e;
  if (overrides.f_y > 0.0) c.f_y = overrides.f_y;
  if (overrides.k_p > 0.0) c.k_p = overrides.k_p;
  if (overrides.d_touch > 0.0) c.d_touch = overrides.d_touch;
  if (overrides.k_d > 0.0) c.k_d = overrides.k_d;
  return c;
}

VirginCurve VirginCurve::from_loading(const LoadingSpec& loading, const StemSection& section,
                                      const MaterialSpec& material, const SourceRef& where) {
  const double D = section.outer_diameter, t = section.wall_thickness;
  const SourceRef curve_ref = sub_ref(where, "curve");
  auto check_touch = [&](double d_touch) {
    if (D > 0.0 && d_touch >= D)
      refuse(curve_ref, "d_touch",
             "a deformation below the outer diameter D = " + number_text(D) + " m",
             number_text(d_touch));
  };
  switch (loading.form) {
    case LoadingSpec::Form::Table:
      return from_table(loading.deformation, loading.force_per_length, sub_ref(where, "table"));
    case LoadingSpec::Form::PlateTest:
      return from_plate_test(loading.gap_reduction, loading.force, loading.sample_length,
                             sub_ref(where, "plate_test"));
    case LoadingSpec::Form::Curve: {
      CurveSpec c = loading.curve;
      check_touch(c.d_touch);
      // The walls of *this* stem touch at (D - 2t) / 2: a law file written for a thicker stem
      // densifies there, not at its own d_touch (physics.md §2, issue 10 "nothing goes through
      // steel").
      if (c.d_touch > 0.0 && D > 0.0 && t > 0.0 && t <= 0.5 * D)
        c.d_touch = std::min(c.d_touch, 0.5 * (D - 2.0 * t));
      if (c.d_touch == 0.0) {
        if (!(D > 0.0 && t > 0.0 && t <= 0.5 * D))
          refuse(curve_ref, "d_touch", "a value > 0 (no stem section to derive (D - 2t)/2 from)",
                 number_text(c.d_touch));
        c.d_touch = 0.5 * (D - 2.0 * t);
      }
      return from_curve(c, curve_ref);
    }
    case LoadingSpec::Form::None:
    case LoadingSpec::Form::Derived: {
      check_touch(loading.curve.d_touch);
      const CurveSpec c = derived_curve(loading.curve, section, material, where);
      return from_curve(c, curve_ref);
    }
  }
  refuse(where, "", "a loading form", "unknown");
}

}  // namespace stemsim
