#pragma once
// A ParaView time series under DIR/vtk/: stems_<NNNNNN>.vtp and links_<NNNNNN>.vtp per frame,
// and stems.pvd / links.pvd listing the frames so far. Every file is written atomically and the
// .pvd files are rewritten after each frame's .vtp files exist, so a killed run leaves a valid
// series of the frames written until then.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "output/records.hpp"

namespace stemsim {

class VtkSeries {
 public:
  /// Creates DIR/vtk (and DIR) if missing; throws std::runtime_error naming the folder when
  /// that fails.
  explicit VtkSeries(const std::filesystem::path& out_dir);

  /// Writes frame number frames_written() at `time` (s). Throws naming the path on failure.
  void write_frame(double time, const std::vector<SegmentRecord>& segments,
                   const std::vector<SurfaceRecord>& surfaces);

  std::size_t frames_written() const { return stems_.size(); }
  const std::filesystem::path& directory() const { return dir_; }  // DIR/vtk

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> stems_, links_;  // (time s, file name)
};

}  // namespace stemsim
