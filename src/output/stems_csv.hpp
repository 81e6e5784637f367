#pragma once
// stems.csv (interface.md "Outputs"): the final state of every segment, one row each.
#include <filesystem>
#include <string>
#include <vector>

#include "output/records.hpp"

namespace stemsim {

/// The header row of stems.csv, without newline.
inline constexpr const char* kStemsCsvHeader = "stem,segment,x0,y0,z0,x1,y1,z1,d_max,d_p,damaged";

/// Header plus one row per record: positions and deformations in m with 17 significant
/// digits, `damaged` as 0 or 1. Lines end with '\n'.
std::string format_stems_csv(const std::vector<SegmentRecord>& records);

/// Writes format_stems_csv(records) to `path` atomically; throws naming the path on failure.
void write_stems_csv(const std::filesystem::path& path, const std::vector<SegmentRecord>& records);

}  // namespace stemsim
