#pragma once
// JUnit XML for CI systems (GitLab, Jenkins, GitHub test reporters): one <testsuite> per
// scenario, one <testcase> per expectation; a failed check is a <failure> with expected and
// got, a check that could not be made (missing metric, unstable run) an <error>.
#include <filesystem>
#include <string>
#include <vector>

#include "app/regress_run.hpp"

namespace stemsim {

std::string format_junit(const std::vector<RegressRun>& runs);

/// Writes format_junit(runs) atomically.
void write_junit(const std::filesystem::path& file, const std::vector<RegressRun>& runs);

}  // namespace stemsim
