#pragma once
// Internal: base64 (RFC 4648, with padding) for checkpoint states in JSON
// Lines. decode() is strict: it refuses any character outside the alphabet,
// misplaced padding and non-zero trailing bits, so every state has exactly
// one text.
#include <optional>
#include <string>
#include <string_view>

namespace c3d::journal::base64 {

std::string encode(std::string_view bytes);
std::optional<std::string> decode(std::string_view text);

}  // namespace c3d::journal::base64
