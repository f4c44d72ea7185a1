#include "sample_stream_codec.h"

#include <algorithm>
#include <bit>

#include <sqlite3.h>

#include "c3d/core/journal/journal_store.h"
#include "sample_bits.h"

namespace c3d::journal::sqlite {

namespace {

// Exact products of 64-bit values and 2^-32 ratios (GCC and Clang).
__extension__ typedef __int128 i128;

// ---- bits, least significant first ----

class BitWriter {
 public:
  BitWriter(std::string& out, uint64_t& acc, int& fill) : out_(out), acc_(acc), fill_(fill) {}
  /// The low n bits of v (n <= 64).
  void put(uint64_t v, int n) {
    if (n > 56) {
      put(v & 0xFFFFFFFFu, 32);
      put(v >> 32, n - 32);
      return;
    }
    if (n == 0) return;
    if (n < 64) v &= (uint64_t{1} << n) - 1;
    acc_ |= v << fill_;
    fill_ += n;
    while (fill_ >= 8) {
      out_.push_back(static_cast<char>(acc_ & 0xFF));
      acc_ >>= 8;
      fill_ -= 8;
    }
  }
  void bit(bool b) { put(b ? 1 : 0, 1); }
  /// Any unsigned number: its bit width in 7 bits, then the bits below its
  /// leading one.
  void number(uint64_t v) {
    const int w = std::bit_width(v);
    put(static_cast<uint64_t>(w), 7);
    if (w > 1) put(v, w - 1);
  }

 private:
  std::string& out_;
  uint64_t& acc_;
  int& fill_;
};

class BitReader {
 public:
  BitReader(std::string_view d, int64_t first) : d_(d), first_(first) {}
  [[noreturn]] void corrupt(const std::string& why) const {
    throw JournalError("the journal is corrupt: the sample chunk at record " +
                           std::to_string(first_) + " " + why,
                       SQLITE_CORRUPT);
  }
  uint64_t get(int n) {
    if (n > 56) {
      const uint64_t lo = get(32);
      return lo | (get(n - 32) << 32);
    }
    while (fill_ < n) {
      if (p_ >= d_.size()) corrupt("ends early");
      acc_ |= static_cast<uint64_t>(static_cast<unsigned char>(d_[p_++])) << fill_;
      fill_ += 8;
    }
    const uint64_t v = n == 0 ? 0 : acc_ & ((uint64_t{1} << n) - 1);
    acc_ = n == 0 ? acc_ : acc_ >> n;
    fill_ -= n;
    return v;
  }
  bool bit() { return get(1) != 0; }
  uint64_t number() {
    const int w = static_cast<int>(get(7));
    if (w > 64) corrupt("has an oversized number");
    if (w <= 1) return static_cast<uint64_t>(w);
    return (uint64_t{1} << (w - 1)) | get(w - 1);
  }
  /// Every byte read, and the padding of the last one zero.
  bool done() const { return p_ == d_.size() && acc_ == 0; }

 private:
  std::string_view d_;
  std::size_t p_ = 0;
  uint64_t acc_ = 0;
  int fill_ = 0;
  int64_t first_;
};

// ---- values as order-preserving integers ----

uint64_t ordered(uint64_t bits, bool is32) {
  if (is32) {
    const auto b = static_cast<uint32_t>(bits);
    return (b >> 31) ? static_cast<uint32_t>(~b) : (b ^ 0x80000000u);
  }
  return (bits >> 63) ? ~bits : (bits ^ (uint64_t{1} << 63));
}
uint64_t unordered(uint64_t o, bool is32) {
  if (is32) {
    const auto x = static_cast<uint32_t>(o);
    return (x >> 31) ? (x ^ 0x80000000u) : static_cast<uint32_t>(~x);
  }
  return (o >> 63) ? (o ^ (uint64_t{1} << 63)) : ~o;
}
uint64_t zigzag_w(uint64_t diff, bool is32) {
  if (is32) {
    const auto d = static_cast<int32_t>(static_cast<uint32_t>(diff));
    return static_cast<uint32_t>((static_cast<uint32_t>(d) << 1) ^ static_cast<uint32_t>(d >> 31));
  }
  const auto d = static_cast<int64_t>(diff);
  return (static_cast<uint64_t>(d) << 1) ^ static_cast<uint64_t>(d >> 63);
}
uint64_t unzigzag_w(uint64_t z, bool is32) {
  if (is32) {
    const auto u = static_cast<uint32_t>(z);
    return static_cast<uint32_t>((u >> 1) ^ (0u - (u & 1)));
  }
  return (z >> 1) ^ (0 - (z & 1));
}
uint64_t zigzag64(int64_t v) { return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63); }
int64_t unzigzag64(uint64_t z) { return static_cast<int64_t>(z >> 1) ^ -static_cast<int64_t>(z & 1); }

}  // namespace

// ---- the coder's state ----

struct StreamState {
  struct Track {
    bool seen = false;
    unsigned char mask = 0x7F;  // bit k: value k is a float
    int64_t buttons = 0;
    int hist = 0;               // samples in the history, newest first (at most 3)
    bool timed[3] = {};
    int64_t ns[3] = {};
    uint64_t o[3][7] = {};      // ordered values
    uint8_t len[7] = {};        // bit length of each value's last residual
    uint8_t tlen = 0;           // of the time's
    bool quad[7] = {};          // the quadratic prediction was closer last time
  };
  // By device id, grown to the largest id seen (a reset keeps the memory).
  std::vector<Track> tracks;
  std::vector<int32_t> next_device;  // the device that came after this one last time (0: none)
  int64_t prev_device = 0;
  bool prev_timed = false;
  int64_t prev_ns = 0;
  unsigned char prev_mask = 0x7F;
  uint64_t last_o[7] = {};  // the stream's last value of each component
  unsigned char last_mask = 0;  // bit k: last_o[k] is of a float (and valid)
  unsigned char last_valid = 0;

  void reset() {
    tracks.clear();
    next_device.clear();
    prev_device = 0;
    prev_timed = false;
    prev_ns = 0;
    prev_mask = 0x7F;
    last_mask = last_valid = 0;
  }
  /// The track of a device id in 1..kMaxStreamDevices.
  Track& track(int64_t device) {
    const auto d = static_cast<std::size_t>(device);
    if (d >= tracks.size()) {
      tracks.resize(d + 1);
      next_device.resize(d + 1, 0);
    }
    return tracks[d];
  }
  /// The device predicted to come next (0: none).
  int64_t predicted_device() const {
    return prev_device > 0 ? next_device[static_cast<std::size_t>(prev_device)] : 0;
  }

  /// Predicted time (ns) of the next timed sample of `t`.
  int64_t predict_ns(const Track& t) const {
    if (t.hist >= 2 && t.timed[0] && t.timed[1]) return t.ns[0] + (t.ns[0] - t.ns[1]);
    return prev_timed ? prev_ns : 0;
  }

  /// The time steps of the next sample of `t` (at ns, if timed) as
  /// fixed-point (2^-32) ratios, the same for its seven values: h/a (linear),
  /// a/b and h(h+a)/(a(a+b)) (quadratic), with h the step to it, a and b the
  /// two steps before. Equal steps when a time is not in nanoseconds; not
  /// usable (the last value is the prediction) when the steps are degenerate.
  struct Steps {
    bool linear = false, quadratic = false;
    i128 r1 = 0, r0 = 0, q = 0;
  };
  static Steps steps_of(const Track& t, bool timed, int64_t ns) {
    Steps s;
    if (t.hist < 2) return s;
    constexpr int64_t kMaxStep = int64_t{1} << 31;
    constexpr i128 kMaxRatio = i128{1} << 40;
    int64_t h = 1, a = 1, b = 1;
    const bool times = timed && t.timed[0] && t.timed[1] && (t.hist < 3 || t.timed[2]);
    if (times) {
      h = ns - t.ns[0];
      a = t.ns[0] - t.ns[1];
      b = t.hist >= 3 ? t.ns[1] - t.ns[2] : 1;
      if (a <= 0 || h < 0 || h > kMaxStep || a > kMaxStep) return s;
    }
    s.r1 = (i128{h} << 32) / a;
    if (s.r1 > kMaxRatio) return s;
    s.linear = true;
    if (t.hist < 3 || b <= 0 || b > kMaxStep) return s;
    s.r0 = (i128{a} << 32) / b;
    s.q = ((i128{h} * (h + a)) << 32) / (i128{a} * (a + b));
    s.quadratic = s.r0 <= kMaxRatio && s.q <= kMaxRatio;
    return s;
  }

  /// The linear and quadratic predictions of value k of the next sample of
  /// `t`, in 128-bit integers: exact, the same everywhere.
  void predict(const Track& t, const Steps& st, int k, bool is32, uint64_t& lin, uint64_t& quad) const {
    const uint64_t zero = is32 ? 0x80000000u : uint64_t{1} << 63;
    if (t.hist == 0) {
      const bool ok = (last_valid >> k & 1) && ((last_mask >> k & 1) != 0) == is32;
      lin = quad = ok ? last_o[k] : zero;
      return;
    }
    lin = quad = t.o[0][k];
    if (!st.linear) return;
    const i128 o0 = t.o[0][k];
    const i128 d1 = o0 - i128{t.o[1][k]};
    const i128 top = is32 ? i128{0xFFFFFFFFu} : i128{~uint64_t{0}};
    auto clamp = [&](i128 v) { return static_cast<uint64_t>(std::clamp<i128>(v, 0, top)); };
    lin = quad = clamp(o0 + ((d1 * st.r1) >> 32));
    if (!st.quadratic) return;
    const i128 d0 = i128{t.o[1][k]} - i128{t.o[2][k]};
    quad = clamp(o0 + ((d1 * st.r1 + (d1 - ((d0 * st.r0) >> 32)) * st.q) >> 32));
  }

  /// After a sample of `t` with these ordered values: the history, the
  /// stream's last values and the choice of prediction.
  void update(Track& t, int64_t device, bool timed, int64_t ns, unsigned char mask,
              const uint64_t o[7], const uint64_t lin[7], const uint64_t quad[7]) {
    if (t.hist >= 3)
      for (int k = 0; k < 7; ++k) {
        const i128 el = i128{o[k]} - i128{lin[k]}, eq = i128{o[k]} - i128{quad[k]};
        t.quad[k] = (eq < 0 ? -eq : eq) < (el < 0 ? -el : el);
      }
    for (int s = 2; s > 0; --s) {
      t.timed[s] = t.timed[s - 1];
      t.ns[s] = t.ns[s - 1];
      std::copy(t.o[s - 1], t.o[s - 1] + 7, t.o[s]);
    }
    t.timed[0] = timed;
    t.ns[0] = ns;
    std::copy(o, o + 7, t.o[0]);
    t.hist = std::min(t.hist + 1, 3);
    t.seen = true;
    t.mask = mask;
    std::copy(o, o + 7, last_o);
    last_mask = mask;
    last_valid = 0x7F;
    prev_mask = mask;
    if (prev_device > 0) next_device[static_cast<std::size_t>(prev_device)] = static_cast<int32_t>(device);
    prev_device = device;
    if (timed) prev_ns = ns;
    prev_timed = timed;
  }
};

namespace {

/// A residual's bit length against the previous one: 0 same, 10s one more or
/// less, 110s two, 111 then the length in 7 bits; then the bits below its
/// leading one.
void put_residual(BitWriter& w, uint64_t z, uint8_t& len) {
  const int n = std::bit_width(z);
  const int d = n - len;
  if (d == 0) {
    w.bit(false);
  } else if (d == 1 || d == -1) {
    w.bit(true), w.bit(false), w.bit(d < 0);
  } else if (d == 2 || d == -2) {
    w.bit(true), w.bit(true), w.bit(false), w.bit(d < 0);
  } else {
    w.bit(true), w.bit(true), w.bit(true), w.put(static_cast<uint64_t>(n), 7);
  }
  if (n > 1) w.put(z, n - 1);
  len = static_cast<uint8_t>(n);
}
uint64_t get_residual(BitReader& r, uint8_t& len, int max_bits) {
  int n = len;
  if (r.bit()) {
    if (!r.bit()) n += r.bit() ? -1 : 1;
    else if (!r.bit()) n += r.bit() ? -2 : 2;
    else n = static_cast<int>(r.get(7));
  }
  if (n < 0 || n > max_bits) r.corrupt("has an invalid value length");
  len = static_cast<uint8_t>(n);
  if (n <= 1) return static_cast<uint64_t>(n);
  return (uint64_t{1} << (n - 1)) | r.get(n - 1);
}

}  // namespace

// ---- encoder ----

SampleStreamEncoder::SampleStreamEncoder() : state_(std::make_unique<StreamState>()) {}
SampleStreamEncoder::~SampleStreamEncoder() = default;

void SampleStreamEncoder::next_chunk(bool key) {
  if (key) {
    state_->reset();
    since_key_ = 0;
  }
  data_.clear();
  acc_ = 0;
  fill_ = 0;
  finished_ = false;
  count_ = 0;
  key_pending_ = key;  // base_ is settled by the first add
}

const std::string& SampleStreamEncoder::finish() {
  if (!finished_ && fill_ > 0) {
    data_.push_back(static_cast<char>(acc_ & 0xFF));
    acc_ = 0;
    fill_ = 0;
  }
  finished_ = true;
  return data_;
}

void SampleStreamEncoder::add(uint64_t idx, int64_t device, const Sample& s, const unsigned char* tag) {
  StreamState& st = *state_;
  if (device < 1 || device > kMaxStreamDevices)
    throw JournalError("a journal holds at most " + std::to_string(kMaxStreamDevices) + " devices");
  if (count_ == 0) {
    first_ = idx;
    last_ = idx - 1;
    if (key_pending_) base_ = idx;
    key_pending_ = false;
  }
  BitWriter w(data_, acc_, fill_);
  // Record index.
  const uint64_t delta = idx - last_;
  w.bit(delta == 1);
  if (delta != 1) w.number(delta - 2);
  // Device.
  StreamState::Track& t = st.track(device);
  const bool same_device = st.predicted_device() == device;
  w.bit(same_device);
  if (!same_device) w.number(static_cast<uint64_t>(device));
  // Time.
  int64_t ns = 0;
  const bool timed = time_as_ns(s.t, ns);
  w.bit(timed);
  if (timed) put_residual(w, zigzag64(ns - st.predict_ns(t)), t.tlen);
  else w.put(bits_of(s.t), 64);
  // Buttons.
  w.bit(s.buttons == t.buttons);
  if (s.buttons != t.buttons) w.number(static_cast<uint64_t>(s.buttons));
  t.buttons = s.buttons;
  // Pose.
  const double values[7] = {s.pos.x(), s.pos.y(), s.pos.z(), s.rot[0], s.rot[1], s.rot[2], s.rot[3]};
  uint64_t o[7];
  unsigned char mask = 0;
  for (int k = 0; k < 7; ++k) {
    uint32_t f;
    if (is_float(values[k], f)) {
      mask |= static_cast<unsigned char>(1u << k);
      o[k] = ordered(f, true);
    } else {
      o[k] = ordered(bits_of(values[k]), false);
    }
  }
  const unsigned char expected_mask = t.seen ? t.mask : st.prev_mask;
  w.bit(mask == expected_mask);
  if (mask != expected_mask) w.put(mask, 7);
  if (t.seen && mask != t.mask) t.hist = 0;  // other kinds: no history to predict from
  uint64_t lin[7], quad[7];
  const StreamState::Steps steps = StreamState::steps_of(t, timed, ns);
  for (int k = 0; k < 7; ++k) {
    const bool is32 = mask >> k & 1;
    st.predict(t, steps, k, is32, lin[k], quad[k]);
    const uint64_t pred = t.hist >= 3 && t.quad[k] ? quad[k] : lin[k];
    put_residual(w, zigzag_w(o[k] - pred, is32), t.len[k]);
  }
  st.update(t, device, timed, ns, mask, o, lin, quad);
  uint64_t tag_bits = 0;
  for (std::size_t i = 0; i < kSampleTagBytes; ++i) tag_bits |= static_cast<uint64_t>(tag[i]) << (8 * i);
  w.put(tag_bits, 32);
  last_ = idx;
  ++count_;
  ++since_key_;
}

// ---- decoder ----

SampleStreamDecoder::SampleStreamDecoder() : state_(std::make_unique<StreamState>()) {}
SampleStreamDecoder::~SampleStreamDecoder() = default;

void SampleStreamDecoder::decode(std::string_view data, int64_t first_idx, int64_t last_idx,
                                 int64_t count, int64_t base, std::vector<ChunkSample>& out) {
  out.clear();
  BitReader r(data, first_idx);
  if (first_idx < 0 || last_idx < first_idx) r.corrupt("has an invalid index range");
  if (count < 1 || count > kMaxChunkSamples || count - 1 > last_idx - first_idx)
    r.corrupt("has an invalid sample count");
  // A sample takes 45 bits at least: refuse a count the data cannot hold
  // before reserving anything.
  if (static_cast<uint64_t>(count) > data.size() * 8 / 45) r.corrupt("is shorter than its count says");
  if (base == first_idx) {
    state_->reset();
    base_ = base;
  } else if (!have_state_ || base != base_ || first_idx <= last_) {
    r.corrupt("does not continue the chunk before it (base " + std::to_string(base) + ")");
  }
  have_state_ = false;  // until this chunk decodes completely
  StreamState& st = *state_;
  out.reserve(static_cast<std::size_t>(count));
  uint64_t prev = static_cast<uint64_t>(first_idx) - 1;
  for (int64_t i = 0; i < count; ++i) {
    ChunkSample s;
    const uint64_t delta = r.bit() ? 1 : r.number() + 2;
    if (delta < 1 || delta > static_cast<uint64_t>(last_idx - first_idx) + 1)
      r.corrupt("has an invalid record index");
    s.idx = prev + delta;
    if (s.idx > static_cast<uint64_t>(last_idx)) r.corrupt("has a record index past its end");
    if (i == 0 && s.idx != static_cast<uint64_t>(first_idx)) r.corrupt("does not start at its first record");
    prev = s.idx;
    int64_t device = 0;
    if (r.bit()) {
      device = st.predicted_device();
    } else {
      const uint64_t d = r.number();
      device = d <= static_cast<uint64_t>(kMaxStreamDevices) ? static_cast<int64_t>(d) : 0;
    }
    if (device < 1) r.corrupt("has an invalid device id");
    s.device = device;
    StreamState::Track& t = st.track(device);
    const bool timed = r.bit();
    int64_t ns = 0;
    if (timed) {
      const int64_t pred = st.predict_ns(t);
      const uint64_t z = get_residual(r, t.tlen, 64);
      const int64_t res = unzigzag64(z);
      if (res <= -(int64_t{1} << 60) || res >= (int64_t{1} << 60)) r.corrupt("has an invalid time");
      ns = pred + res;
      if (ns <= -kMaxNs || ns >= kMaxNs) r.corrupt("has an invalid time");
      s.t = static_cast<double>(ns) / 1e9;
    } else {
      s.t = double_of(r.get(64));
    }
    if (!r.bit()) {
      const uint64_t b = r.number();
      if (b == static_cast<uint64_t>(t.buttons) || b > static_cast<uint64_t>(INT64_MAX))
        r.corrupt("has an invalid button mask");
      t.buttons = static_cast<int64_t>(b);
    }
    s.buttons = t.buttons;
    const unsigned char expected_mask = t.seen ? t.mask : st.prev_mask;
    unsigned char mask = expected_mask;
    if (!r.bit()) {
      mask = static_cast<unsigned char>(r.get(7));
      if (mask == expected_mask) r.corrupt("has an invalid value mask");
    }
    if (t.seen && mask != t.mask) t.hist = 0;
    uint64_t o[7], lin[7], quad[7];
    const StreamState::Steps steps = StreamState::steps_of(t, timed, ns);
    for (int k = 0; k < 7; ++k) {
      const bool is32 = mask >> k & 1;
      st.predict(t, steps, k, is32, lin[k], quad[k]);
      const uint64_t pred = t.hist >= 3 && t.quad[k] ? quad[k] : lin[k];
      const uint64_t z = get_residual(r, t.len[k], is32 ? 32 : 64);
      o[k] = pred + unzigzag_w(z, is32);
      if (is32) o[k] &= 0xFFFFFFFFu;
      const uint64_t bits = unordered(o[k], is32);
      s.pose[k] = is32 ? double_of_float_bits(static_cast<uint32_t>(bits)) : double_of(bits);
    }
    st.update(t, device, timed, ns, mask, o, lin, quad);
    const uint64_t tag = r.get(32);
    for (std::size_t b = 0; b < kSampleTagBytes; ++b) s.tag[b] = static_cast<unsigned char>(tag >> (8 * b));
    out.push_back(s);
  }
  if (prev != static_cast<uint64_t>(last_idx)) r.corrupt("does not end at its last record");
  if (!r.done()) r.corrupt("has bytes after its last sample");
  have_state_ = true;
  last_ = last_idx;
}

}  // namespace c3d::journal::sqlite
