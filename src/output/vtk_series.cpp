#include "output/vtk_series.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <system_error>

#include "core/atomic_file.hpp"
#include "output/vtk_xml.hpp"

namespace stemsim {

VtkSeries::VtkSeries(const std::filesystem::path& out_dir) : dir_(out_dir / "vtk") {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) {
    throw std::runtime_error("cannot create folder " + dir_.string() + ": " + ec.message());
  }
}

VtkSeries::VtkSeries(const std::filesystem::path& out_dir, Frames stems, Frames links)
    : VtkSeries(out_dir) {
  stems_ = std::move(stems);
  links_ = std::move(links);
  write_file_atomically(dir_ / "stems.pvd", format_pvd(stems_));
  write_file_atomically(dir_ / "links.pvd", format_pvd(links_));
}

void VtkSeries::write_frame(double time, const std::vector<SegmentRecord>& segments,
                            const std::vector<SurfaceRecord>& surfaces) {
  const std::size_t frame = frames_written();
  const std::string stems_file = fmt::format("stems_{:06d}.vtp", frame);
  const std::string links_file = fmt::format("links_{:06d}.vtp", frame);
  write_file_atomically(dir_ / stems_file, format_stems_vtp(time, segments));
  write_file_atomically(dir_ / links_file, format_links_vtp(time, surfaces));
  stems_.emplace_back(time, stems_file);
  links_.emplace_back(time, links_file);
  write_file_atomically(dir_ / "stems.pvd", format_pvd(stems_));
  write_file_atomically(dir_ / "links.pvd", format_pvd(links_));
}

}  // namespace stemsim
