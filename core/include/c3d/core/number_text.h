#pragma once
// Numbers as text for messages, labels and keys, locale-free (std::to_chars):
// the one formatter of the tree, so that a value reads the same in a status
// line, an error, a report and a panel.
#include <charconv>
#include <string>

namespace c3d {

/// The shortest text that reads back as the same double ("0.1", "1e+300").
inline std::string round_trip_text(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// At most `significant` significant digits, trailing zeros dropped, exponent
/// form for large and small magnitudes: printf's %.{significant}g ("0.25",
/// "86400", "1e+09" with 6; 17 digits always read back as the same double).
inline std::string number_text(double v, int significant = 6) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant);
  return std::string(buf, r.ptr);
}

}  // namespace c3d
