#pragma once
// A number as short text for messages: "0.25", "86400", "1e+09" (printf's
// %g), so that an error shows the value a file held, not 0.250000.
#include <cstdio>
#include <string>

namespace c3d::ar {

inline std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace c3d::ar
