#pragma once
// Unguessable strings from OpenSSL's generator: join codes and teacher
// tokens. A join code is what a student types: Crockford's base-32 alphabet
// (no I, L, O, U; typed ones read as 1, 1, 0), grouped by four:
// "K7QX-MP4R-2HWZ" is 12 symbols of 32, 60 bits.
#include <string>
#include <string_view>

namespace c3d::classroom {

std::string make_join_code();
/// A typed code in the form make_join_code gives (case, dashes, spaces and
/// look-alikes forgiven).
std::string normalized_join_code(std::string_view typed);
/// 32 random bytes as 64 hexadecimal digits.
std::string make_token();
/// Compares in time independent of where the strings differ.
bool same_secret(std::string_view a, std::string_view b);

}  // namespace c3d::classroom
