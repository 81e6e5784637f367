#include "output/stems_csv.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "output/number_format.hpp"

namespace stemsim {

std::string format_stems_csv(const std::vector<SegmentRecord>& records) {
  std::string out = kStemsCsvHeader;
  out += '\n';
  for (const SegmentRecord& r : records) {
    out += fmt::format("{},{}", r.stem, r.segment);
    for (const Vec3* p : {&r.p0, &r.p1}) {
      for (int k = 0; k < 3; ++k) out += ',' + exact_number((*p)[k]);
    }
    out += ',' + exact_number(r.d_max) + ',' + exact_number(r.d_p);
    out += r.damaged ? ",1\n" : ",0\n";
  }
  return out;
}

void write_stems_csv(const std::filesystem::path& path, const std::vector<SegmentRecord>& records) {
  write_file_atomically(path, format_stems_csv(records));
}

}  // namespace stemsim
