#pragma once
// The CSS and the plotting script embedded in every HTML report (no network access needed).
namespace stemsim::report_assets {

extern const char* const kStyle;
extern const char* const kScript;

}  // namespace stemsim::report_assets
