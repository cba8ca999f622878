// ece/viz/xml.hpp — text made safe for SVG (XML 1.0) content and attribute values.
//
// Usage:
//   out << "<text>" << ece::viz::xmlEscape(label) << "</text>";
//
// The five markup characters become entities; control characters other than tab and newline,
// which XML 1.0 does not allow at all, become '?' (a problem or planner name read from a user's
// file must never make the picture unreadable).
#pragma once

#include <string>

namespace ece::viz {

inline std::string xmlEscape(const std::string& s) {
  std::string r;
  r.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '&':
        r += "&amp;";
        break;
      case '"':
        r += "&quot;";
        break;
      default:
        r += (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') ? '?' : ch;
    }
  }
  return r;
}

}  // namespace ece::viz
