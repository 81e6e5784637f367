#pragma once
// Text made safe for XML 1.0 and HTML (JUnit files, the HTML reports): the five markup
// characters as entities, newlines as &#10; (kept in attribute values), other control
// characters, which XML 1.0 does not allow, as '?'.
#include <string>

namespace stemsim {

inline std::string markup_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += "&#10;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') {
          out += '?';
        } else {
          out += c;
        }
    }
  }
  return out;
}

}  // namespace stemsim
