#pragma once
// Text of VTK XML files (ASCII format, VTK file format 0.1) that ParaView reads directly:
// PolyData (.vtp) for stems and link surfaces, and the Collection (.pvd) that makes a series.
#include <string>
#include <utility>
#include <vector>

#include "output/records.hpp"

namespace stemsim {

/// Stems as PolyData: each segment one line cell with its own 2 points (p0, p1).
/// Point data (same value at both ends): radius (m), d_max (m), d_p (m), damaged (0/1).
/// Cell data: stem, segment. Field data TimeValue = time (s).
std::string format_stems_vtp(double time, const std::vector<SegmentRecord>& segments);

/// Link surfaces as PolyData: all given links in one piece, triangles as polygon cells with
/// cell data link_id = first_link_id + index of the surface in `surfaces`. Field data
/// TimeValue = time (s). Throws std::invalid_argument for a triangle index outside its
/// surface's vertices.
std::string format_links_vtp(double time, const std::vector<SurfaceRecord>& surfaces, int first_link_id = 0);

/// Collection file: one DataSet (timestep, file) per entry, in order, `parts_per_step`
/// consecutive entries per timestep (part 0, 1, ...: ParaView shows them as the blocks of one
/// dataset). File names are written as given (relative to the .pvd's folder).
std::string format_pvd(const std::vector<std::pair<double, std::string>>& timesteps,
                       std::size_t parts_per_step = 1);

}  // namespace stemsim
