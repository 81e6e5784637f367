#include "fit/fit_plot.hpp"

#include <algorithm>

#include "contact/virgin_curve.hpp"

namespace stemsim {

PlotSpec fit_plot(const ContactFit& fit, const FitOptions& o, const std::string& title) {
  PlotSpec p;
  p.title = title;
  p.x_label = o.mapping.kind == TestKind::Plate ? "gap reduction (mm)" : "overlap (mm)";
  p.y_label = "force (N)";
  PlotSeries measured{"measured", {}, {}, PlotSeries::Style::Markers};
  PlotSeries replay{"fitted law (replayed history)", {}, {}, PlotSeries::Style::Line};
  for (std::size_t i = 0; i < fit.force.size(); ++i) {
    measured.x.push_back(1e3 * fit.displacement[i]);
    measured.y.push_back(fit.force[i]);
    replay.x.push_back(1e3 * fit.displacement[i]);
    replay.y.push_back(fit.predicted_force[i]);
  }
  PlotSeries virgin{"fitted virgin curve", {}, {}, PlotSeries::Style::Line};
  const VirginCurve curve = VirginCurve::from_curve(fit.curve, SourceRef{});
  const double end = *std::max_element(fit.displacement.begin(), fit.displacement.end());
  constexpr int kSamples = 200;
  for (int i = 0; i <= kSamples; ++i) {
    const double delta = end * i / kSamples;  // m, measured displacement
    virgin.x.push_back(1e3 * delta);
    virgin.y.push_back(o.mapping.force(curve.force(o.mapping.deformation(delta))));
  }
  p.series = {measured, replay, virgin};
  return p;
}

}  // namespace stemsim
