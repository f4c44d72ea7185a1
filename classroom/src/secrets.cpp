#include "c3d/classroom/secrets.h"

#include <openssl/crypto.h>
#include <openssl/rand.h>

#include "c3d/classroom/class_error.h"
#include "c3d/core/journal/record_digest.h"

namespace c3d::classroom {

namespace {

void random_bytes(unsigned char* out, int n) {
  if (RAND_bytes(out, n) != 1) throw ClassError("OpenSSL's random generator failed");
}

}  // namespace

std::string make_join_code() {
  static constexpr char kAlphabet[] = "0123456789ABCDEFGHJKMNPQRSTVWXYZ";  // Crockford's 32
  unsigned char bytes[12];
  random_bytes(bytes, sizeof bytes);
  std::string code;
  for (int i = 0; i < 12; ++i) {
    if (i > 0 && i % 4 == 0) code += '-';
    code += kAlphabet[bytes[i] & 31];
  }
  return code;
}

std::string make_token() {
  unsigned char bytes[32];
  random_bytes(bytes, sizeof bytes);
  return journal::to_hex(bytes, sizeof bytes);
}

std::string normalized_join_code(std::string_view typed) {
  std::string out;
  for (char c : typed) {
    if (c == '-' || c == ' ') continue;
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (c == 'O') c = '0';
    if (c == 'I' || c == 'L') c = '1';
    out += c;
    if (out.size() > 64) break;
  }
  std::string grouped;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (i > 0 && i % 4 == 0) grouped += '-';
    grouped += out[i];
  }
  return grouped;
}

bool same_secret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  return CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

}  // namespace c3d::classroom
