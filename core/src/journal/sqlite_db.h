#pragma once
// Internal: the journal's SQLite connection. Its failures are JournalErrors
// carrying SQLite's extended result code, and its messages name the journal.
#include <string>

#include "c3d/core/journal/journal_store.h"
#include "c3d/core/sqlite/sqlite_db.h"

namespace c3d::journal::sqlite {

using c3d::sql::Stmt;
using c3d::sql::Transaction;

[[noreturn]] inline void raise_journal_error(const std::string& message, int code) {
  throw JournalError(message, code);
}

inline constexpr c3d::sql::ErrorPolicy kJournalErrors{"the journal", &raise_journal_error};

class Db : public c3d::sql::Db {
 public:
  Db(const std::string& path, int flags) : c3d::sql::Db(path, flags, kJournalErrors) {}
};

}  // namespace c3d::journal::sqlite
