#pragma once
// Internal: exact, locale-free text for the canonical serialization.
#include <charconv>
#include <cstdint>
#include <string>

#include "c3d/core/vec.h"

namespace c3d::canonical {

/// Appends the double in hexadecimal float notation (exact, round-trips).
inline void append(std::string& out, double d) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::hex);
  out.append(buf, r.ptr);
  out.push_back(' ');
}
inline void append(std::string& out, const Vec3& v) {
  append(out, v.x());
  append(out, v.y());
  append(out, v.z());
}
inline void append(std::string& out, int64_t i) {
  out += std::to_string(i);
  out.push_back(' ');
}
/// Length-prefixed so that no string can imitate a field boundary.
inline void append(std::string& out, const std::string& s) {
  out += std::to_string(s.size());
  out.push_back(':');
  out += s;
  out.push_back(' ');
}

}  // namespace c3d::canonical
