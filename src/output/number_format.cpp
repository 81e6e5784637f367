#include "output/number_format.hpp"

#include <fmt/format.h>

namespace stemsim {

std::string exact_number(double x) { return fmt::format("{:.17g}", x); }

}  // namespace stemsim
