#pragma once
// The fitted law as a contact parameter block (interface.md), readable as a scenario
// `params:` file. Fit quality, standard errors and notes go into comments: the reader refuses
// unknown keys.
#include <string>

#include "fit/contact_fit.hpp"

namespace stemsim {

struct FitReportContext {
  std::string measurement_file;
  FitOptions options;
};

/// The keys of the block: `model: plastic`, `loading: {curve: ...}`, `plasticity: {...}` and,
/// when `damage` found a crack, `damage: {crack_deformation, damaged: {...}}`.
std::string contact_block_yaml(const CurveSpec& curve, const PlasticitySpec& plasticity,
                               const DamageFit& damage);

/// The YAML text: a comment header (source, test, mapping, fit quality, standard errors,
/// notes), then contact_block_yaml.
std::string contact_params_yaml(const ContactFit& fit, const FitReportContext& context);

/// Fit quality, parameters with standard errors, damage and notes as plain lines (the text
/// printed to stdout and into the comments).
std::string fit_summary_text(const ContactFit& fit, const FitReportContext& context);

/// `text` with "# " before every line.
std::string as_comments(const std::string& text);

}  // namespace stemsim
