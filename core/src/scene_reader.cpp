#include "c3d/core/scene_reader.h"

namespace c3d {

namespace {

/// Rejects invalid UTF-8 up front so that the JSON parser's message does not
/// have to be relied on for binary garbage.
bool is_valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = s[i];
    const int n = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2
                : (c & 0xF8) == 0xF0 ? 3 : -1;
    if (n < 0 || i + n >= s.size() + (n == 0)) return false;
    for (int k = 1; k <= n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    i += n + 1;
  }
  return true;
}

}  // namespace

nlohmann::json parse_command_line(const std::string& line) {
  if (line.size() > kMaxLineBytes)
    throw Error("the line is too long (" + std::to_string(line.size()) + " bytes; at most " +
                std::to_string(kMaxLineBytes) + ")");
  if (line.find('\0') != std::string::npos || !is_valid_utf8(line))
    throw Error("the line is not text (binary data or invalid UTF-8)");
  int depth = 0;
  bool too_deep = false;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(
        line,
        [&](int d, nlohmann::json::parse_event_t, nlohmann::json&) {
          depth = d;
          if (d > kMaxJsonDepth) too_deep = true;
          return !too_deep;
        },
        true);
  } catch (const nlohmann::json::exception& e) {
    if (too_deep) throw Error("the JSON is nested too deeply (more than 16 levels)");
    std::string what = e.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] ": drop it.
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw Error("malformed JSON: " + what);
  }
  if (too_deep) throw Error("the JSON is nested too deeply (more than 16 levels)");
  if (!j.is_object()) throw Error("expected a JSON object with \"op\"");
  return j;
}

void read_scene(std::istream& in,
                const std::function<void(std::size_t, const nlohmann::json&)>& on_command) {
  std::string line;
  std::size_t number = 0;
  while (true) {
    line.clear();
    // Read by hand so that an enormous line cannot exhaust memory.
    int ch;
    bool any = false, too_long = false;
    while ((ch = in.get()) != EOF) {
      any = true;
      if (ch == '\n') break;
      if (line.size() <= kMaxLineBytes) line.push_back(static_cast<char>(ch));
      else too_long = true;
    }
    if (!any) break;
    ++number;
    if (too_long)
      throw LineError(number, "the line is too long (more than " + std::to_string(kMaxLineBytes) +
                                  " bytes)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    nlohmann::json command;
    try {
      command = parse_command_line(line);
    } catch (const Error& e) {
      throw LineError(number, e.what());
    }
    try {
      on_command(number, command);
    } catch (const LineError&) {
      throw;
    } catch (const Error& e) {
      throw LineError(number, e.what());
    }
  }
}

}  // namespace c3d
