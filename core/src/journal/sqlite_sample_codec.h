#pragma once
// Internal: codec 1, the sample encoding of schema version 1 (docs/journal.md
// "Sample chunks"), read in journals migrated from version 1; the encoder is
// kept for the tests that make version-1 files. Schema version 2 writes
// sample streams (sample_stream_codec.h). One chunk holds the samples of one
// committed batch; it is decoded on its own.
//
// Per sample: a flags byte, the device id, the record index (as a delta),
// the time (integer nanoseconds as a delta when t == ns / 1e9 exactly, else
// the raw double), the button mask, the seven pose values (each as a float
// when the double is exactly a float, else as a double; or, when shorter, as
// differences from the same device's previous sample in the chunk) and the
// first four bytes of the record's chain digest. Every decoded value is
// bit-identical to the encoded one.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "c3d/core/journal/records.h"

namespace c3d::journal::sqlite {

/// Bytes of a sample's digest kept in its chunk.
inline constexpr std::size_t kSampleTagBytes = 4;
/// At most this many samples in one chunk (a reader refuses more).
inline constexpr int64_t kMaxChunkSamples = 65536;

struct ChunkSample {
  uint64_t idx = 0;       // record index
  int64_t device = 0;     // devices.id
  double t = 0;
  std::array<double, 7> pose{};  // x y z, w x y z
  int64_t buttons = 0;
  std::array<unsigned char, kSampleTagBytes> tag{};
};

class ChunkEncoder {
 public:
  void clear();
  bool empty() const { return count_ == 0; }
  int64_t count() const { return count_; }
  uint64_t first_idx() const { return first_; }
  uint64_t last_idx() const { return last_; }
  const std::string& data() const { return data_; }

  /// Appends a sample; `idx` must be greater than the previous one.
  void add(uint64_t idx, int64_t device, const Sample& s, const unsigned char* tag);

 private:
  struct DeviceState {
    int64_t id;
    unsigned char mask;  // bit k: value k is a float
    uint64_t words[7];   // the values' bits (a float's in the low 32)
  };
  DeviceState* state_of(int64_t device);

  std::string data_;
  int64_t count_ = 0;
  uint64_t first_ = 0, last_ = 0;
  int64_t prev_ns_ = 0;
  std::vector<DeviceState> devices_;  // the devices of this chunk so far
};

/// Decodes the chunk stored as (first_idx, last_idx, count, data) into
/// `out` (cleared first). Throws JournalError ("sample chunk at record N is
/// corrupt: ...") for anything that is not a well-formed chunk.
void decode_chunk(std::string_view data, int64_t first_idx, int64_t last_idx, int64_t count,
                  std::vector<ChunkSample>& out);

}  // namespace c3d::journal::sqlite
