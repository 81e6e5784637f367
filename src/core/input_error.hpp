#pragma once
// Bad input from a user file: names the file, line, key and what was expected.
// The CLI turns it into exit code 2.
#include <stdexcept>
#include <string>

namespace stemsim {

class InputError : public std::runtime_error {
 public:
  /// line <= 0 means "no line" (e.g. a missing file). key may be empty.
  InputError(std::string file, int line, std::string key, std::string expected,
             std::string got = "");

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

/// Exit codes of the command line (interface.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitExpectationFailed = 1,
  kExitBadInput = 2,
  kExitUnstable = 3,
  kExitStopped = 4,  // `run` stopped by SIGINT/SIGTERM: outputs so far and a checkpoint written
};

}  // namespace stemsim
