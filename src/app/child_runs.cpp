#include "app/child_runs.hpp"

#include <cstdlib>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

extern char** environ;

namespace stemsim {
namespace {

namespace fs = std::filesystem;

fs::path self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe)");
  return p;
}

fs::path temporary_log(const fs::path& log) {
  return fs::path(log.string() + fmt::format(".tmp.{}", ::getpid()));
}

pid_t spawn(const fs::path& exe, const ChildJob& job) {
  fs::create_directories(job.log.parent_path());
  const std::string log = temporary_log(job.log).string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> storage{exe.string()};
  storage.insert(storage.end(), job.args.begin(), job.args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", exe.string(), std::strerror(rc)));
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 255;
}

}  // namespace

std::vector<ChildResult> run_children(
    const std::vector<ChildJob>& jobs, int parallel,
    const std::function<void(std::size_t, const ChildResult&)>& on_done) {
  using Clock = std::chrono::steady_clock;
  const fs::path exe = self_executable();
  std::vector<ChildResult> results(jobs.size());
  std::vector<Clock::time_point> started(jobs.size());
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  parallel = std::max(1, parallel);
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      started[next] = Clock::now();
      running.emplace(spawn(exe, jobs[next]), next);
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("waiting for runs: {}", std::strerror(errno)));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t k = it->second;
    running.erase(it);
    results[k].exit_code = exit_code_of(status);
    results[k].seconds = std::chrono::duration<double>(Clock::now() - started[k]).count();
    std::error_code ec;
    fs::rename(temporary_log(jobs[k].log), jobs[k].log, ec);
    if (on_done) on_done(k, results[k]);
  }
  return results;
}

std::vector<std::string> child_thread_args(int requested, int jobs) {
  if (requested > 0) return {"--threads", std::to_string(requested)};
  // Each child chooses its own thread count (`stemsim run` without --threads), capped by
  // OpenMP's OMP_NUM_THREADS, which the children inherit: the cores shared out.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int cap = std::max(1, cores / std::max(1, jobs));
  setenv("OMP_NUM_THREADS", std::to_string(cap).c_str(), 1);
  return {};
}

}  // namespace stemsim
