#pragma once
// Number text used by every output file: 17 significant digits, so a double read back with
// strtod is bit-identical to the one written.
#include <string>

namespace stemsim {

/// "{:.17g}" of x (e.g. "0.10000000000000001"); "nan"/"inf"/"-inf" for non-finite values.
std::string exact_number(double x);

}  // namespace stemsim
