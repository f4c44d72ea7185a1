#pragma once
// Opening a session by what the file holds, not by its name: a SQLite
// journal (it starts with "SQLite format 3") or a JSON Lines session file.
#include <memory>
#include <string>

#include "c3d/core/journal/journal_store.h"

namespace c3d::journal {

/// True when the file starts with SQLite's magic header.
bool is_sqlite_file(const std::string& path);

/// A SqliteJournalReader or a JsonlSessionReader. Throws JournalError.
std::unique_ptr<JournalReader> open_journal_reader(const std::string& path);

}  // namespace c3d::journal
