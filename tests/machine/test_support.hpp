#pragma once
// Helpers of the machine tests: small mesh files (with the support library's TempDir,
// write_text and source_dir).
#include <filesystem>

#include "core/vec.hpp"
#include "repo_paths.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {

/// ASCII STL of an axis-aligned box from lo to hi: 12 facets, each corner written per facet
/// (36 corner records for 8 distinct points), outward normals.
void write_ascii_stl_box(const std::filesystem::path& file, const Vec3& lo, const Vec3& hi);

}  // namespace stemsim::test
