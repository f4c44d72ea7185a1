#pragma once
// Tamper evidence (docs/journal.md "Digest chain"): every record's digest is
//   d_i = F(d_{i-1} || canonical bytes of record i),
// with d_{-1} the header's digest F(32 zero bytes || canonical header) and F
// SHA-256, or HMAC-SHA256 under a teacher's key. Changing, removing or
// inserting a record changes every digest from it on. The canonical bytes are
// independent of any storage, so every store computes the same chain.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "c3d/core/journal/records.h"

namespace c3d::journal {

using Digest = std::array<unsigned char, 32>;

/// Lower-case hexadecimal.
std::string to_hex(const unsigned char* bytes, std::size_t n);
inline std::string to_hex(const Digest& d) { return to_hex(d.data(), d.size()); }

/// Canonical bytes (length-prefixed, little-endian, doubles as IEEE bits;
/// JSON payloads as nlohmann's dump()). They append to `out`. Throw
/// JournalError for a payload that cannot be serialized (invalid UTF-8).
void append_canonical(std::string& out, const SessionHeader& h);
void append_canonical(std::string& out, const Record& r);
void append_canonical(std::string& out, const Sample& s);
void append_canonical(std::string& out, const Checkpoint& c);
/// The same for a command or event given by its fields, its JSON payload
/// already dumped (what a store keeps), so that nothing is dumped twice.
void append_canonical_command(std::string& out, double t, int64_t seq, int64_t user,
                              std::string_view json, const std::optional<std::string>& hash);
void append_canonical_event(std::string& out, double t, std::string_view key, std::string_view json);

class DigestChain {
 public:
  /// Without a key: SHA-256. With a key: HMAC-SHA256 under it.
  explicit DigestChain(std::optional<std::string> key = std::nullopt);
  ~DigestChain();
  DigestChain(const DigestChain&) = delete;
  DigestChain& operator=(const DigestChain&) = delete;

  bool keyed() const { return key_.has_value(); }
  /// "sha-256" or "hmac-sha-256", as the journal records it.
  const char* algorithm() const { return keyed() ? "hmac-sha-256" : "sha-256"; }

  /// F(previous || bytes).
  Digest next(const Digest& previous, std::string_view bytes) const;
  /// The header's digest: F(32 zero bytes || canonical header).
  Digest of_header(const SessionHeader& h) const;

 private:
  std::optional<std::string> key_;
  struct Ctx;
  Ctx* ctx_;
};

}  // namespace c3d::journal
