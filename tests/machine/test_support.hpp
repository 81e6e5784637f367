#pragma once
// Helpers shared by the machine tests: scratch folders, small mesh and URDF files.
#include <filesystem>
#include <string>

#include "core/vec.hpp"

namespace stemsim::test {

/// A fresh folder under the system temp dir, removed when the object dies.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& rel) const { return path_ / rel; }

 private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& file, const std::string& text);

/// ASCII STL of an axis-aligned box from lo to hi: 12 facets, each corner written per facet
/// (36 corner records for 8 distinct points), outward normals.
void write_ascii_stl_box(const std::filesystem::path& file, const Vec3& lo, const Vec3& hi);

/// The shipped data folder (source tree).
std::filesystem::path source_dir();

}  // namespace stemsim::test
