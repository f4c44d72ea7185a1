#include "sqlite_sample_codec.h"

#include <cmath>
#include <cstring>

#include <sqlite3.h>

#include "c3d/core/journal/journal_store.h"
#include "sample_bits.h"

namespace c3d::journal::sqlite {

namespace {

enum : unsigned char {
  kIdxDelta = 0x01,   // the record index is not the previous one + 1: varint delta follows
  kRawTime = 0x02,    // t is a raw double, not a nanosecond delta
  kButtons = 0x04,    // the button mask is not 0: varint follows
  kPoseForm = 0x18,   // bits 3-4: how the seven pose values follow
  kReserved = 0xE0,
};
// Pose forms. Each value is a float (4 bytes) or a double (8 bytes).
enum : unsigned char {
  kMixed = 0x00,      // a mask byte (bit k: value k is a float), then the values
  kAllFloat = 0x08,   // seven floats
  kAllDouble = 0x10,  // seven doubles
  kDelta = 0x18,      // the difference from the device's previous sample in this chunk
                      // (same mask), value by value: bit patterns subtracted as 32- or
                      // 64-bit integers, zigzagged, in 0..4 or 0..8 bytes whose counts come
                      // first: 3 bits each in 3 bytes when all are floats, else 4 bits
                      // each in 4 bytes
};

void put_varint(std::string& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7F) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}
uint64_t zigzag(int64_t v) { return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63); }
int64_t unzigzag(uint64_t v) { return static_cast<int64_t>(v >> 1) ^ -static_cast<int64_t>(v & 1); }

uint64_t zigzag_word(uint64_t diff, bool is32) {
  if (is32) {
    const auto d = static_cast<int32_t>(static_cast<uint32_t>(diff));
    return (static_cast<uint32_t>(d) << 1) ^ static_cast<uint32_t>(d >> 31);
  }
  return zigzag(static_cast<int64_t>(diff));
}
uint64_t unzigzag_word(uint64_t z, bool is32) {
  if (is32) {
    const auto u = static_cast<uint32_t>(z);
    return static_cast<uint32_t>((u >> 1) ^ (0u - (u & 1)));
  }
  return static_cast<uint64_t>(unzigzag(z));
}
int bytes_for(uint64_t v) {
  int n = 0;
  while (v) ++n, v >>= 8;
  return n;
}

void put_le(std::string& out, uint64_t bits, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>(bits >> (8 * i)));
}
class Cursor {
 public:
  Cursor(std::string_view d, int64_t first) : d_(d), first_(first) {}
  bool done() const { return p_ == d_.size(); }
  [[noreturn]] void corrupt(const std::string& why) const {
    throw JournalError("the journal is corrupt: the sample chunk at record " +
                           std::to_string(first_) + " " + why,
                       SQLITE_CORRUPT);
  }
  unsigned char byte() {
    if (p_ >= d_.size()) corrupt("ends early");
    return static_cast<unsigned char>(d_[p_++]);
  }
  uint64_t varint() {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const unsigned char b = byte();
      if (shift == 63 && b > 1) corrupt("has an oversized number");
      v |= static_cast<uint64_t>(b & 0x7F) << shift;
      if (!(b & 0x80)) return v;
    }
    corrupt("has an oversized number");
  }
  uint64_t le(int bytes) {
    if (d_.size() - p_ < static_cast<std::size_t>(bytes)) corrupt("ends early");
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(d_[p_ + i])) << (8 * i);
    p_ += bytes;
    return v;
  }

 private:
  std::string_view d_;
  std::size_t p_ = 0;
  int64_t first_;
};

}  // namespace

void ChunkEncoder::clear() {
  data_.clear();
  count_ = 0;
  first_ = last_ = 0;
  prev_ns_ = 0;
  devices_.clear();
}

ChunkEncoder::DeviceState* ChunkEncoder::state_of(int64_t device) {
  for (auto& d : devices_)
    if (d.id == device) return &d;
  return nullptr;
}

void ChunkEncoder::add(uint64_t idx, int64_t device, const Sample& s, const unsigned char* tag) {
  if (count_ == 0) {
    first_ = idx;
    last_ = idx - 1;
  }
  const uint64_t delta = idx - last_;
  const double values[7] = {s.pos.x(), s.pos.y(), s.pos.z(), s.rot[0], s.rot[1], s.rot[2], s.rot[3]};
  uint64_t words[7];
  unsigned char mask = 0;
  int raw_bytes = 0;
  for (int k = 0; k < 7; ++k) {
    uint32_t f;
    if (is_float(values[k], f)) {
      mask |= static_cast<unsigned char>(1u << k);
      words[k] = f;
      raw_bytes += 4;
    } else {
      words[k] = bits_of(values[k]);
      raw_bytes += 8;
    }
  }
  unsigned char form = mask == 0x7F ? kAllFloat : mask == 0 ? kAllDouble : kMixed;
  if (form == kMixed) ++raw_bytes;
  // The delta form, if this device came before in the chunk and it is shorter.
  DeviceState* prev = state_of(device);
  uint64_t zz[7];
  int lengths[7];
  if (prev && prev->mask == mask) {
    int delta_bytes = mask == 0x7F ? 3 : 4;
    for (int k = 0; k < 7; ++k) {
      const bool is32 = mask & (1u << k);
      zz[k] = zigzag_word(words[k] - prev->words[k], is32);
      lengths[k] = bytes_for(zz[k]);
      delta_bytes += lengths[k];
    }
    if (delta_bytes < raw_bytes) form = kDelta;
  }
  int64_t ns = 0;
  const bool ns_time = time_as_ns(s.t, ns);
  unsigned char flags = form;
  if (delta != 1) flags |= kIdxDelta;
  if (!ns_time) flags |= kRawTime;
  if (s.buttons != 0) flags |= kButtons;

  data_.push_back(static_cast<char>(flags));
  put_varint(data_, static_cast<uint64_t>(device));
  if (flags & kIdxDelta) put_varint(data_, delta);
  if (ns_time) {
    put_varint(data_, zigzag(ns - prev_ns_));
    prev_ns_ = ns;
  } else {
    put_le(data_, bits_of(s.t), 8);
  }
  if (flags & kButtons) put_varint(data_, static_cast<uint64_t>(s.buttons));
  if (form == kDelta) {
    uint64_t packed = 0;
    const int width = mask == 0x7F ? 3 : 4;
    for (int k = 0; k < 7; ++k) packed |= static_cast<uint64_t>(lengths[k]) << (width * k);
    put_le(data_, packed, mask == 0x7F ? 3 : 4);
    for (int k = 0; k < 7; ++k) put_le(data_, zz[k], lengths[k]);
  } else {
    if (form == kMixed) data_.push_back(static_cast<char>(mask));
    for (int k = 0; k < 7; ++k) put_le(data_, words[k], (mask & (1u << k)) ? 4 : 8);
  }
  data_.append(reinterpret_cast<const char*>(tag), kSampleTagBytes);
  if (!prev) {
    devices_.push_back({device, mask, {}});
    prev = &devices_.back();
  }
  prev->mask = mask;
  std::copy(words, words + 7, prev->words);
  last_ = idx;
  ++count_;
}

void decode_chunk(std::string_view data, int64_t first_idx, int64_t last_idx, int64_t count,
                  std::vector<ChunkSample>& out) {
  out.clear();
  Cursor c(data, first_idx);
  if (first_idx < 0 || last_idx < first_idx) c.corrupt("has an invalid index range");
  if (count < 1 || count > kMaxChunkSamples || count - 1 > last_idx - first_idx)
    c.corrupt("has an invalid sample count");
  // Each sample takes at least 1 + 1 + 1 + 3 + 4 bytes: refuse a count the
  // data cannot hold before reserving anything.
  if (static_cast<uint64_t>(count) > data.size() / 10) c.corrupt("is shorter than its count says");
  out.reserve(static_cast<std::size_t>(count));
  struct Device {
    int64_t id;
    unsigned char mask;
    uint64_t words[7];
  };
  std::vector<Device> devices;  // at most `count`
  uint64_t prev = static_cast<uint64_t>(first_idx) - 1;
  int64_t prev_ns = 0;
  for (int64_t i = 0; i < count; ++i) {
    ChunkSample s;
    const unsigned char flags = c.byte();
    if (flags & kReserved) c.corrupt("has an invalid flags byte");
    const uint64_t device = c.varint();
    if (device > static_cast<uint64_t>(INT32_MAX)) c.corrupt("has an invalid device id");
    s.device = static_cast<int64_t>(device);
    const uint64_t delta = (flags & kIdxDelta) ? c.varint() : 1;
    if (delta == 0 || delta > static_cast<uint64_t>(last_idx - first_idx) + 1)
      c.corrupt("has an invalid record index");
    s.idx = prev + delta;
    if (s.idx > static_cast<uint64_t>(last_idx)) c.corrupt("has a record index past its end");
    if (i == 0 && s.idx != static_cast<uint64_t>(first_idx)) c.corrupt("does not start at its first record");
    prev = s.idx;
    if (flags & kRawTime) {
      s.t = double_of(c.le(8));
    } else {
      const int64_t ns = prev_ns + unzigzag(c.varint());
      if (ns <= -kMaxNs || ns >= kMaxNs) c.corrupt("has an invalid time");
      prev_ns = ns;
      s.t = static_cast<double>(ns) / 1e9;
    }
    if (flags & kButtons) {
      const uint64_t b = c.varint();
      if (b == 0 || b > static_cast<uint64_t>(INT64_MAX)) c.corrupt("has an invalid button mask");
      s.buttons = static_cast<int64_t>(b);
    }
    Device* dev = nullptr;
    for (auto& d : devices)
      if (d.id == s.device) dev = &d;
    const unsigned char form = flags & kPoseForm;
    unsigned char mask = 0;
    uint64_t words[7];
    if (form == kDelta) {
      if (!dev) c.corrupt("has a difference to a sample it does not hold");
      mask = dev->mask;
      const bool floats = mask == 0x7F;
      const uint64_t packed = c.le(floats ? 3 : 4);
      const int width = floats ? 3 : 4;
      if (packed >> (7 * width)) c.corrupt("has invalid value lengths");
      for (int k = 0; k < 7; ++k) {
        const bool is32 = mask & (1u << k);
        const int len = static_cast<int>((packed >> (width * k)) & ((1u << width) - 1));
        if (len > (is32 ? 4 : 8)) c.corrupt("has invalid value lengths");
        const uint64_t z = c.le(len);
        if (len > 0 && (z >> (8 * (len - 1))) == 0) c.corrupt("has a non-minimal value length");
        words[k] = dev->words[k] + unzigzag_word(z, is32);
        if (is32) words[k] &= 0xFFFFFFFFu;
      }
    } else {
      mask = form == kAllFloat ? 0x7F : 0;
      if (form == kMixed) {
        mask = c.byte();
        if (mask == 0 || mask >= 0x7F) c.corrupt("has an invalid value mask");
      }
      for (int k = 0; k < 7; ++k) words[k] = c.le((mask & (1u << k)) ? 4 : 8);
    }
    for (int k = 0; k < 7; ++k) {
      if (mask & (1u << k)) {
        s.pose[k] = double_of_float_bits(static_cast<uint32_t>(words[k]));
      } else {
        s.pose[k] = double_of(words[k]);
      }
    }
    for (auto& b : s.tag) b = c.byte();
    if (!dev) {
      devices.push_back({s.device, mask, {}});
      dev = &devices.back();
    }
    dev->mask = mask;
    std::copy(words, words + 7, dev->words);
    out.push_back(s);
  }
  if (prev != static_cast<uint64_t>(last_idx)) c.corrupt("does not end at its last record");
  if (!c.done()) c.corrupt("has bytes after its last sample");
}

}  // namespace c3d::journal::sqlite
