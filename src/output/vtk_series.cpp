#include "output/vtk_series.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <system_error>

#include "core/atomic_file.hpp"
#include "output/vtk_xml.hpp"

namespace stemsim {

VtkSeries::VtkSeries(const std::filesystem::path& out_dir, double index_interval)
    : dir_(out_dir / "vtk"), index_interval_(index_interval) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) {
    throw std::runtime_error("cannot create folder " + dir_.string() + ": " + ec.message());
  }
}

VtkSeries::VtkSeries(const std::filesystem::path& out_dir, Frames stems, Frames links,
                     double index_interval)
    : VtkSeries(out_dir, index_interval) {
  stems_ = std::move(stems);
  links_ = std::move(links);
  links_per_frame_ = stems_.empty() ? 0 : links_.size() / stems_.size();
  write_index();
}

void VtkSeries::write_index() {
  if (index_current_) return;
  write_file_atomically(dir_ / "stems.pvd", format_pvd(stems_));
  write_file_atomically(dir_ / "links.pvd", format_pvd(links_, links_per_frame_));
  index_time_ = std::chrono::steady_clock::now();
  index_current_ = true;
}

void VtkSeries::write_frame(double time, const std::vector<SegmentRecord>& segments,
                            const std::vector<SurfaceRecord>& surfaces) {
  const std::size_t frame = frames_written();
  if (frame > 0 && surfaces.size() != links_per_frame_) {
    throw std::invalid_argument(fmt::format("VTK frame {}: {} link surfaces, the series has {}", frame,
                                            surfaces.size(), links_per_frame_));
  }
  links_per_frame_ = surfaces.size();
  last_vertices_.resize(surfaces.size());
  last_file_.resize(surfaces.size());
  const std::string stems_file = fmt::format("stems_{:06d}.vtp", frame);
  write_file_atomically(dir_ / stems_file, format_stems_vtp(time, segments));
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    // A link where its last file shows it (the same vertices, bit for bit) is not written again.
    if (last_file_[k].empty() || surfaces[k].vertices != last_vertices_[k]) {
      last_file_[k] = fmt::format("link{}_{:06d}.vtp", k, frame);
      write_file_atomically(dir_ / last_file_[k], format_links_vtp(time, {surfaces[k]}, static_cast<int>(k)));
      last_vertices_[k] = surfaces[k].vertices;
    }
    links_.emplace_back(time, last_file_[k]);
  }
  stems_.emplace_back(time, stems_file);
  index_current_ = false;
  if (frame == 0 ||
      std::chrono::duration<double>(std::chrono::steady_clock::now() - index_time_).count() >= index_interval_)
    write_index();
}

}  // namespace stemsim
