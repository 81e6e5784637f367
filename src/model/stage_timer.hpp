#pragma once
// Wall time per named stage of the step (style.md: a step that reads as timed stages).
#include <array>
#include <chrono>
#include <string_view>

namespace stemsim {

enum class Stage : int { Machine, Broadphase, Narrowphase, Joints, BodyForces, Integrate, History, Sensors, Output, Count };

constexpr std::array<std::string_view, static_cast<int>(Stage::Count)> kStageNames = {
    "machine", "broadphase", "narrowphase", "joints", "body_forces",
    "integrate", "history", "sensors", "output"};

class StageTimer {
 public:
  /// Runs `f` and adds its wall time to `stage`.
  template <class F>
  void time(Stage stage, F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    seconds_[static_cast<int>(stage)] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  double seconds(Stage stage) const { return seconds_[static_cast<int>(stage)]; }
  void add(Stage stage, double s) { seconds_[static_cast<int>(stage)] += s; }

 private:
  std::array<double, static_cast<int>(Stage::Count)> seconds_{};
};

}  // namespace stemsim
