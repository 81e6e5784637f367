#pragma once
// Writes a file atomically: content goes to "<path>.tmp.<pid>", is flushed, then renamed
// over <path>. A killed run never leaves a half-written output file.
#include <filesystem>
#include <string_view>

namespace stemsim {

/// Throws std::runtime_error naming the path when writing or renaming fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace stemsim
