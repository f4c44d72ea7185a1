#pragma once
// Client time to session time (shared/spec/classroom.md): one offset per
// connection, fixed at its first message so that the client's own spacing of
// samples is kept; the result is never later than the room's clock (a client
// cannot push the room into the future) and never earlier than the room's
// last record (the interaction layer takes samples in time order, and no
// device's time runs backwards).
#include <optional>

namespace c3d::classroom {

class ConnectionClock {
 public:
  /// Session time of a message sent at client time `t`, received when the
  /// room's clock read `room_now`, the room's last record being at `room_last`.
  double session_time(double t, double room_now, double room_last);
  /// The offset (session minus client time), once the first message came.
  std::optional<double> offset() const { return offset_; }

 private:
  std::optional<double> offset_;
};

}  // namespace c3d::classroom
