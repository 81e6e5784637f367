#pragma once
// Measured vs fitted curves of `stemsim fit` as a plot: force (N) vs gap reduction or
// overlap (mm), the measured points, the fitted law replayed along the measured history and
// the fitted virgin curve.
#include "fit/contact_fit.hpp"
#include "output/svg_plot.hpp"

namespace stemsim {

PlotSpec fit_plot(const ContactFit& fit, const FitOptions& options, const std::string& title);

}  // namespace stemsim
