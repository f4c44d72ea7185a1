#pragma once
// Internal: the header of a room's journal (docs/classroom.md "Journal
// records"): the recording's provenance (recording_provenance.h: recorder,
// place = the room, the student of a per-student room, the start time read
// once from the clock), the room's name, its exercise and given commands.
#include "c3d/classroom/room.h"
#include "c3d/core/journal/records.h"

namespace c3d::classroom {

journal::SessionHeader room_header(const RoomConfig& config);

}  // namespace c3d::classroom
