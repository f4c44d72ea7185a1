#pragma once
// Internal: JSON text from untrusted journals (JSON Lines files, the text
// columns of SQLite journals) parsed within bounds: valid UTF-8, limited
// nesting and number of values, finite numbers only.
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace c3d::journal::json_text {

/// Nesting of a record line: a command of construction.md (at most 16
/// levels, scene_reader.h's kMaxJsonDepth) inside a record object.
inline constexpr int kMaxDepth = 17;
/// JSON values (numbers, strings, ...) in one line or payload.
inline constexpr std::size_t kMaxValues = std::size_t{1} << 17;

bool is_valid_utf8(std::string_view s);

/// Parses `text` as JSON within the bounds above; throws JournalError whose
/// message starts with what is wrong ("malformed JSON: ...", "the JSON is
/// nested too deeply", ...).
nlohmann::ordered_json parse(std::string_view text);

/// nlohmann's dump(), turning its exception into a JournalError.
std::string dump(const nlohmann::ordered_json& j);

}  // namespace c3d::journal::json_text
