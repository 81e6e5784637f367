#include "contact/input_blame.hpp"

#include <fmt/format.h>

namespace stemsim {

std::string number_text(double v) { return fmt::format("{:g}", v); }

}  // namespace stemsim
