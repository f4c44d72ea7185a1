#pragma once
// Internal: the sample codec of schema version 2 (docs/journal.md "Sample
// chunks"). Chunks form streams: a key chunk starts afresh, each later chunk
// of its stream continues the coder's state (every device's last three
// samples), so that the short chunks of live commits (about 20 samples) code
// each sample against its own device's past, like one long chunk would. The
// writer starts a new key chunk once kKeyChunkSamples samples have been coded
// since the last, which bounds what a reader decodes to reach any record.
//
// A sample is a bit stream: whether its record index, device, button mask and
// value kinds are the predicted ones; its time as the residual of a
// per-device linear prediction in integer nanoseconds (or the raw double);
// each pose value as the residual of an integer prediction (time-aware
// linear or quadratic extrapolation of the device's last values, the one that
// was closer last time) on an order-preserving integer image of its bits, as
// a float (32 bits) when the double is exactly one, else as a double (64);
// residual lengths coded against the value's previous length; then the first
// four bytes of the record's chain digest. Integer arithmetic only: decoding
// gives the same bits on every machine. Every decoded value is bit-identical
// to the encoded one.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "c3d/core/journal/records.h"
#include "sqlite_sample_codec.h"

namespace c3d::journal::sqlite {

/// The `codec` of a chunk: version 1's self-contained chunks (migrated
/// journals), version 2's streams.
inline constexpr int64_t kChunkCodecV1 = 1;
inline constexpr int64_t kChunkCodecV2 = 2;
/// Samples coded since the last key chunk after which the next chunk is one.
inline constexpr int64_t kKeyChunkSamples = 4096;
/// Device ids a stream may name (devices.id, from 1).
inline constexpr int64_t kMaxStreamDevices = 4096;

struct StreamState;  // the coder's state, shared by encoder and decoder

class SampleStreamEncoder {
 public:
  SampleStreamEncoder();
  ~SampleStreamEncoder();
  bool empty() const { return count_ == 0; }
  int64_t count() const { return count_; }
  uint64_t first_idx() const { return first_; }
  uint64_t last_idx() const { return last_; }
  /// First index of this chunk's key chunk (its own first index if it is one).
  uint64_t base() const { return base_; }
  /// Samples coded since the key chunk began, this chunk's included.
  int64_t since_key() const { return since_key_; }

  /// Appends a sample; `idx` greater than the previous one, `device` in
  /// 1..kMaxStreamDevices.
  void add(uint64_t idx, int64_t device, const Sample& s, const unsigned char* tag);
  /// The chunk's bytes (complete; valid until the next add or next_chunk).
  const std::string& finish();
  /// Starts the next chunk, continuing the stream or (key) starting afresh.
  void next_chunk(bool key);

 private:
  std::unique_ptr<StreamState> state_;
  std::string data_;
  uint64_t acc_ = 0;  // bits not yet in data_ (fill_ < 8 of them)
  int fill_ = 0;
  bool finished_ = false, key_pending_ = true;
  int64_t count_ = 0, since_key_ = 0;
  uint64_t first_ = 0, last_ = 0, base_ = 0;
};

class SampleStreamDecoder {
 public:
  SampleStreamDecoder();
  ~SampleStreamDecoder();
  /// Decodes one chunk into `out` (cleared first). A key chunk (base ==
  /// first_idx) starts afresh; any other must continue the chunk this decoder
  /// decoded last, of the same base. Throws JournalError ("the journal is
  /// corrupt: the sample chunk at record N ...") for anything malformed.
  void decode(std::string_view data, int64_t first_idx, int64_t last_idx, int64_t count,
              int64_t base, std::vector<ChunkSample>& out);

 private:
  std::unique_ptr<StreamState> state_;
  bool have_state_ = false;
  int64_t base_ = -1, last_ = -1;
};

}  // namespace c3d::journal::sqlite
