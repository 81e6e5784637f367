#include "cli_runner.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {

namespace {

int exit_code_of(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string stemsim_binary() { return STEMSIM_BINARY; }

CliResult run_command(const std::string& command) {
  CliResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) r.output += buffer.data();
  r.exit_code = exit_code_of(::pclose(pipe));
  return r;
}

CliResult run_stemsim(const std::string& args) {
  return run_command(std::string(STEMSIM_BINARY) + " " + args + " 2>&1");
}

CliResult run_stemsim_args(const std::vector<std::string>& args) {
  const TempDir capture("cli");
  std::string command = quoted(STEMSIM_BINARY);
  for (const std::string& a : args) command += " " + quoted(a);
  const auto out = capture / "stdout.txt", err = capture / "stderr.txt";
  command += " >" + quoted(out.string()) + " 2>" + quoted(err.string());
  CliResult r;
  r.exit_code = exit_code_of(std::system(command.c_str()));
  r.output = read_text(out);
  r.err = read_text(err);
  return r;
}

}  // namespace stemsim::test
