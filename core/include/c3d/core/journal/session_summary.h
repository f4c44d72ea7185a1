#pragma once
// What a session holds, for `c3d journal info`: duration, users, devices and
// their sample rates, commands, undos and redos, other records by key.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "c3d/core/journal/journal_store.h"

namespace c3d::journal {

struct DeviceSummary {
  std::string name;
  std::size_t samples = 0;
  double first_t = 0, last_t = 0;
  /// Samples per second over the device's own span (0 for fewer than two).
  double rate_hz() const {
    return samples > 1 && last_t > first_t ? static_cast<double>(samples - 1) / (last_t - first_t) : 0;
  }
};

struct SessionSummary {
  SessionHeader header;
  std::size_t records = 0, samples = 0, commands = 0, events = 0, checkpoints = 0;
  std::size_t undos = 0, redos = 0;
  double first_t = 0, last_t = 0;
  std::vector<DeviceSummary> devices;  // sorted by name
  /// Users seen: the "user" of commands and N of devices hmdN, penN, pipN.
  std::vector<int64_t> users;
  std::map<std::string, std::size_t> events_by_key;
  /// Records whose t is before the previous record's.
  std::size_t out_of_order = 0;
  /// Losses the recorder journaled ("journal_loss" records).
  int64_t dropped_samples = 0, invalid_samples = 0;

  double duration() const { return records ? last_t - first_t : 0; }
};

/// Reads the whole journal once.
SessionSummary summarize_session(const JournalReader& reader);

}  // namespace c3d::journal
