#include "report/html_report.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/markup_escape.hpp"
#include "report/report_assets.hpp"

namespace stemsim {
namespace {

using nlohmann::json;

std::string text_of(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string table_html(const json& table) {
  std::string out = "<table class=\"results\" id=\"results\">\n<thead><tr>";
  for (const json& c : table.value("columns", json::array())) out += "<th>" + markup_escape(text_of(c)) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  const json& rows = table.value("rows", json::array());
  for (const json& row : rows) {
    const std::string status = row.value("status", "");
    out += fmt::format("<tr class=\"result {}\" data-status=\"{}\">", markup_escape(status), markup_escape(status));
    const json& cells = row.value("cells", json::array());
    const std::size_t status_column = table.value("status_column", cells.size() - 1);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      out += i == status_column && !status.empty() ? fmt::format("<td class=\"status-{}\">", markup_escape(status)) : "<td>";
      out += markup_escape(text_of(cells[i])) + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

// The JSON embedded in a <script> element: "</" must not appear in it.
std::string script_safe(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

std::string html_report(const json& data) {
  std::string body;
  body += "<h1>" + markup_escape(data.value("title", "stemsim report")) + "</h1>\n";
  if (data.contains("subtitle"))
    body += "<p class=\"subtitle\">" + markup_escape(data.value("subtitle", "")) + "</p>\n";
  if (data.contains("table")) body += table_html(data["table"]);
  int plot_index = 0;
  for (const json& s : data.value("sections", json::array())) {
    const std::string status = s.value("status", "");
    body += fmt::format("<section class=\"{}\"><h2>{}</h2>\n", markup_escape(status),
                        markup_escape(s.value("title", "")));
    if (s.contains("note")) body += "<p class=\"note\">" + markup_escape(s.value("note", "")) + "</p>\n";
    body += "<div class=\"plots\">\n";
    for (std::size_t p = 0; p < s.value("plots", json::array()).size(); ++p) {
      body += fmt::format("<svg class=\"plot\" data-plot=\"{}\" width=\"460\" height=\"300\" "
                          "viewBox=\"0 0 460 300\" xmlns=\"http://www.w3.org/2000/svg\"></svg>\n",
                          plot_index++);
    }
    body += "</div></section>\n";
  }
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n"
      "<style>{}</style>\n</head>\n<body>\n{}<noscript>The plots need JavaScript.</noscript>\n"
      "<script type=\"application/json\" id=\"report-data\">{}</script>\n<script>{}</script>\n"
      "</body>\n</html>\n",
      markup_escape(data.value("title", "stemsim report")), report_assets::kStyle, body,
      script_safe(data.dump(-1, ' ', false, json::error_handler_t::replace)),
      report_assets::kScript);
}

void write_html_report(const std::filesystem::path& file, const json& data) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  write_file_atomically(file, html_report(data));
}

}  // namespace stemsim
