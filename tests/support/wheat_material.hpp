#pragma once
// The shipped wheat straw material as a scenario `materials:` block (the moduli, wall density and
// joint damping of machines/plate-press/single-stem-plate.yaml, its plate-press contact laws by
// absolute path, and its friction), for the suites that write their own scenarios.
#include <string>

namespace stemsim::test {

/// "materials:\n  wheat:\n ..." ending in a newline; `friction` is the friction map's text.
std::string wheat_materials_yaml(const std::string& friction = "{steel: 0.27, wheat: 0.23}");

}  // namespace stemsim::test
