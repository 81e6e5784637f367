#pragma once
// Building InputErrors for contact parameters: the blamed key is the block's key plus the
// sub-key, e.g. "materials.wheat.contact.steel.loading" + "curve.k_e".
#include <string>

#include "core/input_error.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

/// `where.key` + "." + sub (or just sub when where.key is empty).
inline std::string blamed_key(const SourceRef& where, const std::string& sub) {
  if (where.key.empty()) return sub;
  if (sub.empty()) return where.key;
  return where.key + "." + sub;
}

inline SourceRef sub_ref(const SourceRef& where, const std::string& sub) {
  return SourceRef{where.file, where.line, blamed_key(where, sub)};
}

[[noreturn]] inline void refuse(const SourceRef& where, const std::string& sub,
                                const std::string& expected, const std::string& got) {
  throw InputError(where.file, where.line, blamed_key(where, sub), expected, got);
}

/// Number formatting for "got ..." parts.
std::string number_text(double v);

}  // namespace stemsim
