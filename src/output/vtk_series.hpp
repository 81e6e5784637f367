#pragma once
// A ParaView time series under DIR/vtk/: stems_<NNNNNN>.vtp per frame, and per machine link a
// surface file link<K>_<NNNNNN>.vtp written only when the link has moved since its last file
// (a fixed or held link is written once, and every later frame names that file); stems.pvd
// and links.pvd (one part per link) list the frames so far. Every file is written atomically
// and the .pvd files are rewritten after a frame's .vtp files exist: after the first frame, then
// after a frame when `index_interval` of wall time has passed since the last rewrite, and on
// write_index() (checkpoints, the end of a run). A killed run leaves a valid series of the
// frames listed until then (replacing a file costs the file system a flush: every frame of a
// small run made it a tenth of the run's time).
#include <chrono>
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
  explicit VtkSeries(const std::filesystem::path& out_dir, double index_interval = 1.0 /* s wall */);

  /// (time s, file name) of each frame, in frame order; for the links one entry per link and
  /// frame (the links of a frame in link order).
  using Frames = std::vector<std::pair<double, std::string>>;
  /// A series continued from frames already written (a resumed run): the .pvd files are
  /// rewritten to list exactly those, so frames a killed run wrote after them are replaced.
  VtkSeries(const std::filesystem::path& out_dir, Frames stems, Frames links, double index_interval = 1.0);

  /// Writes frame number frames_written() at `time` (s). Throws naming the path on failure.
  void write_frame(double time, const std::vector<SegmentRecord>& segments,
                   const std::vector<SurfaceRecord>& surfaces);

  /// Rewrites stems.pvd and links.pvd to list every frame written.
  void write_index();

  std::size_t frames_written() const { return stems_.size(); }
  const std::filesystem::path& directory() const { return dir_; }  // DIR/vtk
  const Frames& stems_frames() const { return stems_; }
  const Frames& links_frames() const { return links_; }

 private:
  std::filesystem::path dir_;
  double index_interval_;                              // s wall between .pvd rewrites
  std::chrono::steady_clock::time_point index_time_;  // of the last rewrite
  bool index_current_ = false;                         // the .pvd files list every frame
  Frames stems_, links_;
  std::size_t links_per_frame_ = 0;
  // Per link: the vertices of its last surface file and that file's name ("" none yet).
  std::vector<std::vector<Vec3>> last_vertices_;
  std::vector<std::string> last_file_;
};

}  // namespace stemsim
