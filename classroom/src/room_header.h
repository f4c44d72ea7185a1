#pragma once
// Internal: the header of a room's journal (docs/classroom.md "Journal
// records"): the recorder, the room, its exercise and given commands, the
// student of a per-student room, and the start time read once from the clock.
#include "c3d/classroom/room.h"
#include "c3d/core/journal/records.h"

namespace c3d::classroom {

journal::SessionHeader room_header(const RoomConfig& config);

}  // namespace c3d::classroom
