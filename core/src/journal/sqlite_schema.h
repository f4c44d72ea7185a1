#pragma once
// Internal: the journal's SQLite schema, in one place: the tables of the
// current version (docs/journal.md), creation, the version check and the
// migrations applied at open. Nothing else in the journal looks at versions.
#include <memory>
#include <string>

#include "sqlite_db.h"

namespace c3d::journal::sqlite {

/// PRAGMA application_id of every journal ("c3jl").
inline constexpr int64_t kApplicationId = 0x63336a6c;

/// Version of the journal's SQLite schema (docs/journal.md "Opening,
/// versions, migrations"); the session interchange has its own
/// (kFormatVersion, the header's version). 1: self-contained sample chunks;
/// 2: sample chunks in streams (`codec`, `base`).
inline constexpr int kSchemaVersion = 2;

/// Creates the schema of kSchemaVersion in an empty database and records the
/// digest algorithm ("sha-256" or "hmac-sha-256").
void create_schema(Db& db, const std::string& digest_algorithm);

/// Checks that `db` is a c3d journal this build can read: the application id,
/// the schema version (a newer one is refused with a sentence saying so; an
/// older one is migrated: in place if `writable`, else in an in-memory copy
/// that replaces `db`), and exactly the expected tables and their indexes (no
/// views or triggers: a hostile file cannot make a query do anything but read
/// our tables). Throws JournalError.
void open_schema(std::unique_ptr<Db>& db, const std::string& path, bool writable);

}  // namespace c3d::journal::sqlite
