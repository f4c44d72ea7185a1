#include "c3d/core/journal/record_digest.h"

#include <cstring>

#include <openssl/evp.h>
#include <openssl/hmac.h>

#include "c3d/core/journal/journal_store.h"
#include "journal_json.h"

namespace c3d::journal {

namespace {

void put_u64(std::string& out, uint64_t v) {
  char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<char>(v >> (8 * i));
  out.append(b, 8);
}
void put_i64(std::string& out, int64_t v) { put_u64(out, static_cast<uint64_t>(v)); }
void put_f64(std::string& out, double d) {
  uint64_t bits;
  std::memcpy(&bits, &d, 8);
  put_u64(out, bits);
}
void put_str(std::string& out, std::string_view s) {
  put_u64(out, s.size());
  out.append(s);
}

}  // namespace

std::string to_hex(const unsigned char* bytes, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    s[2 * i] = digits[bytes[i] >> 4];
    s[2 * i + 1] = digits[bytes[i] & 15];
  }
  return s;
}

void append_canonical(std::string& out, const SessionHeader& h) {
  out += "H";
  put_i64(out, h.version);
  put_str(out, json_text::dump(h.fields));
}

void append_canonical_command(std::string& out, double t, int64_t seq, int64_t user,
                              std::string_view json, const std::optional<std::string>& hash) {
  out += "C";
  put_f64(out, t);
  put_i64(out, seq);
  put_i64(out, user);
  put_str(out, json);
  out.push_back(hash ? 1 : 0);
  if (hash) put_str(out, *hash);
}

void append_canonical_event(std::string& out, double t, std::string_view key,
                            std::string_view json) {
  out += "E";
  put_f64(out, t);
  put_str(out, key);
  put_str(out, json);
}

void append_canonical(std::string& out, const Sample& s) {
  out += "S";
  put_f64(out, s.t);
  put_str(out, s.device);
  for (int k = 0; k < 3; ++k) put_f64(out, s.pos[k]);
  for (double q : s.rot) put_f64(out, q);
  put_i64(out, s.buttons);
}

void append_canonical(std::string& out, const Record& r) {
  if (const auto* s = std::get_if<Sample>(&r)) {
    append_canonical(out, *s);
  } else if (const auto* c = std::get_if<CommandRecord>(&r)) {
    append_canonical_command(out, c->t, c->seq, c->user, json_text::dump(c->command), c->hash);
  } else {
    const auto& e = std::get<EventRecord>(r);
    append_canonical_event(out, e.t, e.key, json_text::dump(e.data));
  }
}

void append_canonical(std::string& out, const Checkpoint& c) {
  out += "K";
  put_i64(out, c.seq);
  put_str(out, c.state);
  put_str(out, c.hash);
}

struct DigestChain::Ctx {
  EVP_MD* md = nullptr;
  EVP_MD_CTX* ctx = nullptr;
};

DigestChain::DigestChain(std::optional<std::string> key) : key_(std::move(key)), ctx_(new Ctx) {
  ctx_->md = EVP_MD_fetch(nullptr, "SHA256", nullptr);
  ctx_->ctx = EVP_MD_CTX_new();
  if (!ctx_->md || !ctx_->ctx) {
    EVP_MD_free(ctx_->md);
    EVP_MD_CTX_free(ctx_->ctx);
    delete ctx_;
    throw JournalError("OpenSSL has no SHA-256");
  }
}

DigestChain::~DigestChain() {
  EVP_MD_free(ctx_->md);
  EVP_MD_CTX_free(ctx_->ctx);
  delete ctx_;
}

Digest DigestChain::next(const Digest& previous, std::string_view bytes) const {
  Digest out{};
  unsigned int n = 0;
  if (key_) {
    // One-shot HMAC over previous || bytes.
    std::string buf;
    buf.reserve(previous.size() + bytes.size());
    buf.append(reinterpret_cast<const char*>(previous.data()), previous.size());
    buf.append(bytes);
    if (!HMAC(ctx_->md, key_->data(), static_cast<int>(key_->size()),
              reinterpret_cast<const unsigned char*>(buf.data()), buf.size(), out.data(), &n))
      throw JournalError("HMAC-SHA256 failed");
    return out;
  }
  if (!EVP_DigestInit_ex(ctx_->ctx, ctx_->md, nullptr) ||
      !EVP_DigestUpdate(ctx_->ctx, previous.data(), previous.size()) ||
      !EVP_DigestUpdate(ctx_->ctx, bytes.data(), bytes.size()) ||
      !EVP_DigestFinal_ex(ctx_->ctx, out.data(), &n))
    throw JournalError("SHA-256 failed");
  return out;
}

Digest DigestChain::of_header(const SessionHeader& h) const {
  std::string bytes;
  append_canonical(bytes, h);
  return next(Digest{}, bytes);
}

}  // namespace c3d::journal
