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

  /// (time s, file name) of each frame, in frame order.
  using Frames = std::vector<std::pair<double, std::string>>;
  /// A series continued from frames already written (a resumed run): the .pvd files are
  /// rewritten to list exactly those, so frames a killed run wrote after them are replaced.
  VtkSeries(const std::filesystem::path& out_dir, Frames stems, Frames links);

  /// Writes frame number frames_written() at `time` (s). Throws naming the path on failure.
  void write_frame(double time, const std::vector<SegmentRecord>& segments,
                   const std::vector<SurfaceRecord>& surfaces);

  std::size_t frames_written() const { return stems_.size(); }
  const std::filesystem::path& directory() const { return dir_; }  // DIR/vtk
  const Frames& stems_frames() const { return stems_; }
  const Frames& links_frames() const { return links_; }

 private:
  std::filesystem::path dir_;
  Frames stems_, links_;
};

}  // namespace stemsim
