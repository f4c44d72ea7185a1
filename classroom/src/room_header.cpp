#include "room_header.h"

#include <chrono>

#include "c3d/core/journal/recording_provenance.h"

namespace c3d::classroom {

using nlohmann::ordered_json;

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
  // What shapes the PIP and the commands' seq, so that a replay of the
  // samples lays out the same panel (an exercise's forbidden buttons left
  // out, Check answered or refused as here) and numbers the same commands.
  ordered_json io = {{"first_seq", static_cast<int64_t>(c.given.size()) + 1}, {"hash_drag_moves", false}};
  if (c.self_check) io["self_check"] = true;
  if (c.max_checks > 0) io["max_checks"] = c.max_checks;
  if (!c.forbidden.empty()) io["forbid"] = c.forbidden;
  h.fields["interaction"] = std::move(io);
  return h;
}

}  // namespace c3d::classroom
