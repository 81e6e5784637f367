#pragma once
// Runs jobs as child processes of this executable (`stemsim run ...`), at most N at a time.
// Each child's stdout and stderr go to its own log file, written under a temporary name and
// renamed when the child ends. Children are independent processes, so a run's outputs do not
// depend on what else runs next to it.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace stemsim {

struct ChildJob {
  std::vector<std::string> args;  // arguments after the program name, e.g. {"run", "s.yaml"}
  std::filesystem::path log;      // stdout + stderr of the child
};

struct ChildResult {
  int exit_code = -1;    // a child killed by a signal gives 128 + the signal number
  double seconds = 0.0;  // wall time from start to end
};

/// Results in job order. `on_done(index, result)` is called as each job ends (in completion
/// order).
std::vector<ChildResult> run_children(
    const std::vector<ChildJob>& jobs, int parallel,
    const std::function<void(std::size_t, const ChildResult&)>& on_done = {});

/// The thread arguments of each child when `jobs` run side by side: `--threads requested` if
/// requested > 0; else none (each run chooses, README "Threads"), with OMP_NUM_THREADS set in
/// this process's environment to the cores shared out (at least 1) as the children's cap.
std::vector<std::string> child_thread_args(int requested, int jobs);

}  // namespace stemsim
