#pragma once
// Internal: the bit-level facts about sample values that both chunk codecs
// (sqlite_sample_codec.h) decide on: whether a double is exactly a float,
// whether a time is an exact number of nanoseconds.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace c3d::journal::sqlite {

inline constexpr double kMaxNsTime = 9.0e6;  // seconds; |ns| stays below 2^53
inline constexpr int64_t kMaxNs = int64_t{1} << 53;

inline uint64_t bits_of(double d) {
  uint64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}
inline double double_of(uint64_t b) {
  double d;
  std::memcpy(&d, &b, 8);
  return d;
}
inline double double_of_float_bits(uint32_t fb) {
  float f;
  std::memcpy(&f, &fb, 4);
  return f;
}

/// Whether the double is exactly a float, decided on its bits alone (GCC 12's
/// SLP vectorizer was seen to fold (double)(float)x back to x, so no float
/// round trip is trusted); if so, the float's bits.
inline bool is_float(double d, uint32_t& fbits) {
  const uint64_t b = bits_of(d);
  const uint64_t sign = b >> 63;
  const int e = static_cast<int>((b >> 52) & 0x7FF);
  const uint64_t m = b & ((uint64_t{1} << 52) - 1);
  if (e == 0 && m == 0) {  // +-0
    fbits = static_cast<uint32_t>(sign << 31);
    return true;
  }
  if (e == 0 || e == 0x7FF) return false;  // double subnormals, inf, NaN: kept as doubles
  const int E = e - 1023;
  if (E >= -126 && E <= 127) {  // a normal float: 23 mantissa bits
    if (m & ((uint64_t{1} << 29) - 1)) return false;
    fbits = static_cast<uint32_t>((sign << 31) | (static_cast<uint64_t>(E + 127) << 23) | (m >> 29));
    return true;
  }
  if (E >= -149 && E < -126) {  // a subnormal float: the bits below 2^-149 must be 0
    const int kept = E + 149;  // mantissa bits at or above 2^-149
    if (m & ((uint64_t{1} << (52 - kept)) - 1)) return false;
    const uint64_t significand = (uint64_t{1} << 52) | m;  // 1.m
    fbits = static_cast<uint32_t>((sign << 31) | (significand >> (52 - kept)));
    return true;
  }
  return false;
}

/// t == ns / 1e9 exactly (bit for bit, so -0 and everything else not exact
/// stays raw).
inline bool time_as_ns(double t, int64_t& ns) {
  if (!(std::abs(t) < kMaxNsTime)) return false;
  ns = std::llround(t * 1e9);
  return bits_of(static_cast<double>(ns) / 1e9) == bits_of(t);
}

}  // namespace c3d::journal::sqlite
