#include "room_header.h"

#include <chrono>

#include "c3d/core/journal/recording_provenance.h"

namespace c3d::classroom {

journal::SessionHeader room_header(const RoomConfig& c) {
  journal::SessionHeader h;
  journal::RecordingProvenance p;
  p.recorder = journal::recorder_name("c3d-class serve");
  p.place = c.room;
  if (!c.student.empty()) p.student = c.student;
  // The one clock reading a journal keeps.
  p.start_time = journal::format_utc_time(std::chrono::system_clock::now());
  p.to_header(h);
  h.fields["room"] = c.room;
  h.fields["room_name"] = c.name;
  if (!c.exercise.empty()) h.fields["exercise"] = c.exercise;
  if (!c.given.empty()) h.fields["given"] = c.given;
  return h;
}

}  // namespace c3d::classroom
