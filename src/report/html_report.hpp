#pragma once
// One self-contained HTML report (no network: inline CSS, JS and SVG) with a result table and
// line plots, for `stemsim regress --report` and `stemsim sweep --report`.
//
// The data is plain JSON:
//   {"title": "...", "subtitle": "...",
//    "table": {"columns": ["scenario", ...], "rows": [{"cells": [...], "status": "pass|fail|error|"}],
//              "status_column": k (the cell coloured by status; default the last)},
//    "sections": [{"title": "...", "status": "pass|fail|error|", "note": "... (optional)",
//                  "plots": [{"title", "x_label", "y_label",
//                             "series": [{"name", "x": [...], "y": [...], "points": false}]}]}]}
// The table is static HTML; the plots are drawn into inline SVG by the embedded script, which
// marks each drawn plot `data-drawn="true"` with its point count in `data-points`, and the
// body `data-plots-drawn` / `data-plots-total` when it is done.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace stemsim {

std::string html_report(const nlohmann::json& data);

/// Writes html_report(data) atomically.
void write_html_report(const std::filesystem::path& file, const nlohmann::json& data);

}  // namespace stemsim
