#include "c3d/classroom/connection_clock.h"

#include <algorithm>

namespace c3d::classroom {

double ConnectionClock::session_time(double t, double room_now, double room_last) {
  if (!offset_) offset_ = room_now - t;
  return std::max(room_last, std::min(t + *offset_, room_now));
}

}  // namespace c3d::classroom
