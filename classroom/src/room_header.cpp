#include "room_header.h"

#include <chrono>
#include <ctime>

namespace c3d::classroom {

namespace {

/// Now as ISO 8601 UTC, to the second: the one clock reading a journal keeps.
std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

journal::SessionHeader room_header(const RoomConfig& c) {
  journal::SessionHeader h;
  h.fields["recorder"] = std::string("c3d-class serve ") + C3D_VERSION;
  h.fields["room"] = c.room;
  h.fields["room_name"] = c.name;
  h.fields["start_time"] = utc_now();
  if (!c.student.empty()) h.fields["student"] = c.student;
  if (!c.exercise.empty()) h.fields["exercise"] = c.exercise;
  if (!c.given.empty()) h.fields["given"] = c.given;
  return h;
}

}  // namespace c3d::classroom
