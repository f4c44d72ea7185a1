#include "journal_json.h"

#include <cmath>

#include "c3d/core/journal/journal_store.h"

namespace c3d::journal::json_text {

bool is_valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t n;
    uint32_t cp;
    if (c < 0x80) {
      if (c == 0) return false;
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3, cp = c & 0x07;
    } else {
      return false;
    }
    if (s.size() - i <= n) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF.
    if ((n == 1 && cp < 0x80) || (n == 2 && cp < 0x800) || (n == 3 && cp < 0x10000) ||
        cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
      return false;
    i += n + 1;
  }
  return true;
}

nlohmann::ordered_json parse(std::string_view text) {
  if (!is_valid_utf8(text)) throw JournalError("the text is not valid UTF-8 (or holds a NUL byte)");
  std::size_t values = 0;
  bool too_deep = false, too_many = false, not_finite = false;
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(
        text.begin(), text.end(),
        [&](int depth, nlohmann::ordered_json::parse_event_t event, nlohmann::ordered_json& v) {
          if (depth > kMaxDepth) too_deep = true;
          if (event == nlohmann::ordered_json::parse_event_t::value) {
            if (++values > kMaxValues) too_many = true;
            if (v.is_number_float() && !std::isfinite(v.get<double>())) not_finite = true;
          }
          return !(too_deep || too_many || not_finite);
        },
        true);
  } catch (const nlohmann::json::exception& e) {
    if (too_deep)
      throw JournalError("the JSON is nested too deeply (more than " + std::to_string(kMaxDepth) +
                         " levels)");
    if (too_many)
      throw JournalError("the JSON holds too many values (more than " +
                         std::to_string(kMaxValues) + ")");
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    if (e.id == 406) throw JournalError("a number is out of range: " + what);
    throw JournalError("malformed JSON: " + what);
  }
  if (too_deep)
    throw JournalError("the JSON is nested too deeply (more than " + std::to_string(kMaxDepth) +
                       " levels)");
  if (too_many)
    throw JournalError("the JSON holds too many values (more than " + std::to_string(kMaxValues) +
                       ")");
  if (not_finite) throw JournalError("a number is not finite");
  return j;
}

std::string dump(const nlohmann::ordered_json& j) {
  try {
    return j.dump();
  } catch (const nlohmann::json::exception&) {
    throw JournalError("a JSON payload cannot be serialized (its text is not valid UTF-8)");
  }
}

}  // namespace c3d::journal::json_text
