#pragma once
// The activity of every user of a session (journal/activity.h) from its
// records; a session of samples only is replayed through the interaction
// layer first, whose commands and UI events are then what is counted.
#include <vector>

#include "c3d/core/journal/activity.h"
#include "c3d/core/journal/journal_store.h"

namespace c3d::interaction {

/// Throws what reading the journal throws, and c3d::Error for a header whose
/// interaction options are malformed.
std::vector<journal::UserActivity> session_activity(const journal::JournalReader& reader,
                                                    const journal::ActivityOptions& options = {});

}  // namespace c3d::interaction
