#pragma once
// The records of a session (shared/spec/session.md): header, tracker samples,
// commands with the state hash after them, user-interface events, and the
// checkpoints that make seeking fast. In memory, independent of any storage.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "c3d/core/vec.h"

namespace c3d::journal {

/// Version of the session interchange format (the header's "version"). The
/// SQLite store's schema has a version of its own (docs/journal.md).
inline constexpr int kFormatVersion = 1;

struct SessionHeader {
  int version = kFormatVersion;
  /// Everything else the header holds (users, devices, student, exercise,
  /// program version, calibration), kept verbatim.
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();
};

struct Sample {
  double t = 0;          // seconds since the session's start
  std::string device;    // "pen0", "hmd1", "pip0", ...
  Vec3 pos = Vec3::Zero();                       // metres, world frame
  std::array<double, 4> rot{1, 0, 0, 0};         // unit quaternion w, x, y, z
  int64_t buttons = 0;                           // bit 0 primary, bit 1 secondary
};

struct CommandRecord {
  double t = 0;
  int64_t seq = 0;                  // 1-based position among commands
  int64_t user = 0;
  nlohmann::ordered_json command;   // a command of construction.md
  std::optional<std::string> hash;  // state hash after the command, if recorded
};

/// Any other record (selection, menu, preview, latency, detections...): its
/// key and payload, kept verbatim so that unknown records survive round trips.
struct EventRecord {
  double t = 0;
  std::string key;
  nlohmann::ordered_json data;
};

using Record = std::variant<Sample, CommandRecord, EventRecord>;

/// A serialized construction after command `seq` (see ConstructionSnapshot).
struct Checkpoint {
  int64_t seq = 0;
  std::string state;  // opaque bytes
  std::string hash;   // state hash of the restored construction
};

inline double time_of(const Record& r) {
  return std::visit([](const auto& x) { return x.t; }, r);
}

}  // namespace c3d::journal
