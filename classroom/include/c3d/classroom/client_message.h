#pragma once
// A message a student's client sends over its WebSocket
// (shared/spec/classroom.md "The student's connection"), parsed and checked.
// Clients are untrusted: anything malformed, out of range or unknown is a
// ClassError with a sentence saying what was wrong, and nothing of it is
// applied or journaled.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "c3d/core/interaction/pose.h"
#include "c3d/core/vec.h"

namespace c3d::classroom {

/// A tracker sample of one of the user's devices (the server adds the index).
struct SampleMessage {
  double t = 0;  // the client's clock, seconds
  interaction::DeviceType device = interaction::DeviceType::Pen;
  Vec3 pos = Vec3::Zero();                // metres, world frame
  std::array<double, 4> rot{1, 0, 0, 0};  // unit quaternion w, x, y, z
  int64_t buttons = 0;                    // bit 0 primary, bit 1 secondary
};

/// A key of the desktop key map (desktop_rig.h), down or up.
struct KeyMessage {
  double t = 0;
  std::string key;
  bool down = true;
};

/// A headset's placement of the world (shared/spec/classroom.md "Coordinates
/// in a headset"): where the user put the world's origin and axes, as the
/// pose of the world frame in the XR reference space after its y-up to z-up
/// turn. The client maps its poses with it; the room journals it.
struct PlaceMessage {
  double t = 0;
  Vec3 pos = Vec3::Zero();
  std::array<double, 4> rot{1, 0, 0, 0};
};

/// {"ping": n}: answered with {"type": "pong", "n": n, "t": session time}.
struct PingMessage {
  double n = 0;
};

using ClientMessage = std::variant<SampleMessage, KeyMessage, PlaceMessage, PingMessage>;

/// Positions beyond this many metres from the origin are refused.
inline constexpr double kMaxCoordinate = 1000.0;
/// A client's clock beyond this many seconds is refused (about 31 years).
inline constexpr double kMaxClientTime = 1e9;

/// Parses one text message. Throws ClassError.
ClientMessage parse_client_message(std::string_view text);

}  // namespace c3d::classroom
