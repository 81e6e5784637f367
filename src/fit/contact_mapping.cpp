#include "fit/contact_mapping.hpp"

namespace stemsim {

std::string_view test_kind_name(TestKind kind) {
  return kind == TestKind::Plate ? "plate" : "stem-stem";
}

}  // namespace stemsim
