#include "app/regress_junit.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/markup_escape.hpp"

namespace stemsim {
std::string format_junit(const std::vector<RegressRun>& runs) {
  int tests = 0, failures = 0, errors = 0;
  double time = 0.0;
  for (const RegressRun& r : runs) {
    tests += static_cast<int>(r.results.size());
    failures += count_failed(r);
    errors += count_errors(r);
    time += r.seconds;
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<testsuites name=\"stemsim regress\" tests=\"{}\" failures=\"{}\" "
                     "errors=\"{}\" time=\"{:.3f}\">\n",
                     tests, failures, errors, time);
  for (const RegressRun& r : runs) {
    const std::string suite = markup_escape(r.scenario.name);
    out += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" "
                       "time=\"{:.3f}\" file=\"{}\">\n",
                       suite, r.results.size(), count_failed(r), count_errors(r), r.seconds,
                       markup_escape(r.file.string()));
    for (const ExpectationResult& x : r.results) {
      out += fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"0\"", suite,
                         markup_escape(x.name));
      if (x.passed) {
        out += "/>\n";
        continue;
      }
      const char* tag = x.error ? "error" : "failure";
      out += fmt::format(">\n      <{} message=\"{}\" type=\"{}\">expected: {}&#10;got: {}&#10;"
                         "tolerance: {}</{}>\n    </testcase>\n",
                         tag, markup_escape(x.message), x.error ? "error" : "expectation",
                         markup_escape(x.expected), markup_escape(x.error ? x.message : x.got),
                         markup_escape(x.tolerance), tag);
    }
    if (!r.log.empty()) out += fmt::format("    <system-out>{}</system-out>\n", markup_escape(r.log));
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

void write_junit(const std::filesystem::path& file, const std::vector<RegressRun>& runs) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  write_file_atomically(file, format_junit(runs));
}

}  // namespace stemsim
