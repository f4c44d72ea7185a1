#pragma once
// Reading scene files (JSON Lines, construction.md "Files").
#include <functional>
#include <istream>
#include <string>

#include <nlohmann/json.hpp>

#include "c3d/core/errors.h"

namespace c3d {

/// A problem at a line of a scene or session file.
class LineError : public Error {
 public:
  LineError(std::size_t line, const std::string& message)
      : Error(message), line_(line) {}
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

/// Limits that keep hostile files bounded.
inline constexpr std::size_t kMaxLineBytes = 1 << 20;  // 1 MiB
inline constexpr int kMaxJsonDepth = 16;

/// Calls `on_command(line_number, command)` for every non-blank, non-comment
/// line. Throws LineError for malformed lines (bad JSON, not an object, no
/// "op", too long, too deeply nested, not UTF-8) and wraps CommandErrors
/// thrown by `on_command` into LineErrors with the line number.
void read_scene(std::istream& in,
                const std::function<void(std::size_t, const nlohmann::json&)>& on_command);

/// Parses one line as a JSON object with the limits above. Throws Error.
nlohmann::json parse_command_line(const std::string& line);

}  // namespace c3d
