#pragma once
// The fitted law as a contact parameter block (interface.md), readable as a scenario
// `params:` file. Fit quality and notes go into comments: the reader refuses unknown keys.
#include <string>

#include "fit/contact_fit.hpp"

namespace stemsim {

struct FitReportContext {
  std::string measurement_file;
  FitOptions options;
};

/// The YAML text: a comment header (source, test, mapping, fit quality, notes), then
/// `model: plastic`, `loading: {curve: ...}`, `plasticity: {...}`.
std::string contact_params_yaml(const ContactFit& fit, const FitReportContext& context);

/// Fit quality and notes as plain lines (the text printed to stdout and into the comments).
std::string fit_summary_text(const ContactFit& fit, const FitReportContext& context);

}  // namespace stemsim
