#include "sqlite_schema.h"

#include <set>
#include <vector>

#include "c3d/core/journal/records.h"

namespace c3d::journal::sqlite {

namespace {

struct Table {
  const char* name;
  const char* sql;  // exactly as created (SQLite keeps the text)
};

// The tables of schema version 2. A later version changes this list and adds
// a migration below.
const Table kTables[] = {
    {"schema_version", "CREATE TABLE schema_version (version INTEGER NOT NULL)"},
    {"meta", "CREATE TABLE meta (name TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID"},
    {"header",
     "CREATE TABLE header (id INTEGER PRIMARY KEY CHECK (id = 1), version INTEGER NOT NULL, "
     "fields TEXT NOT NULL, digest BLOB NOT NULL)"},
    {"devices", "CREATE TABLE devices (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE)"},
    {"sample_chunks",
     "CREATE TABLE sample_chunks (first_idx INTEGER PRIMARY KEY, last_idx INTEGER NOT NULL, "
     "count INTEGER NOT NULL, codec INTEGER NOT NULL, base INTEGER NOT NULL, data BLOB NOT NULL)"},
    {"commands",
     "CREATE TABLE commands (idx INTEGER PRIMARY KEY, seq INTEGER NOT NULL UNIQUE, t REAL NOT "
     "NULL, user INTEGER NOT NULL, command TEXT NOT NULL, hash TEXT, digest BLOB NOT NULL)"},
    {"events",
     "CREATE TABLE events (idx INTEGER PRIMARY KEY, t REAL NOT NULL, name TEXT NOT NULL, data "
     "TEXT NOT NULL, digest BLOB NOT NULL)"},
    {"checkpoints",
     "CREATE TABLE checkpoints (seq INTEGER PRIMARY KEY, state BLOB NOT NULL, hash TEXT NOT NULL, "
     "digest BLOB NOT NULL)"},
    {"chain",
     "CREATE TABLE chain (id INTEGER PRIMARY KEY, records INTEGER NOT NULL, digest BLOB NOT NULL, "
     "closed INTEGER NOT NULL)"},
};

/// A step from schema version `from` to `from + 1`, run inside a transaction.
struct Migration {
  int from;
  const char* sql;
};
const std::vector<Migration> kMigrations = {
    // 1 -> 2: sample chunks say how they are coded (`codec`: version 1's are
    // self-contained, codec 1) and where their stream starts (`base`: a
    // self-contained chunk is its own). The data is kept as it is.
    {1,
     "ALTER TABLE sample_chunks RENAME TO sample_chunks_v1;"
     "CREATE TABLE sample_chunks (first_idx INTEGER PRIMARY KEY, last_idx INTEGER NOT NULL, "
     "count INTEGER NOT NULL, codec INTEGER NOT NULL, base INTEGER NOT NULL, data BLOB NOT NULL);"
     "INSERT INTO sample_chunks (first_idx, last_idx, count, codec, base, data) "
     "SELECT first_idx, last_idx, count, 1, first_idx, data FROM sample_chunks_v1 ORDER BY first_idx;"
     "DROP TABLE sample_chunks_v1;"},
};

void migrate(Db& db, const std::string& path, int version) {
  while (version < kSchemaVersion) {
    const Migration* step = nullptr;
    for (const auto& m : kMigrations)
      if (m.from == version) step = &m;
    if (!step)
      throw JournalError(path + ": journal schema version " + std::to_string(version) +
                         " cannot be upgraded to version " + std::to_string(kSchemaVersion) +
                         " by this build");
    Transaction tx(db, "BEGIN IMMEDIATE");
    db.exec(step->sql);
    Stmt up(db, "UPDATE schema_version SET version = ?1");
    up.bind(1, int64_t{version + 1}).run();
    tx.commit();
    ++version;
  }
}

void check_objects(Db& db, const std::string& path) {
  std::set<std::string> seen;
  Stmt s(db, "SELECT type, name, tbl_name, sql FROM sqlite_master");
  while (s.step()) {
    const std::string type(s.text(0, "a schema object's type"));
    const std::string name(s.text(1, "a schema object's name"));
    const std::string table(s.text(2, "a schema object's table"));
    if (type == "index" && s.is_null(3) && name.rfind("sqlite_autoindex_" + table + "_", 0) == 0) {
      bool ours = false;
      for (const auto& t : kTables) ours |= table == t.name;
      if (ours) continue;
    }
    const Table* expected = nullptr;
    for (const auto& t : kTables)
      if (name == t.name) expected = &t;
    if (type != "table" || !expected || s.is_null(3) || s.text(3, "a table's SQL") != expected->sql)
      throw JournalError(path + ": not a c3d journal of schema version " +
                         std::to_string(kSchemaVersion) + ": unexpected " + type + " '" +
                         name.substr(0, 60) + "'");
    seen.insert(name);
  }
  for (const auto& t : kTables)
    if (!seen.count(t.name))
      throw JournalError(path + ": not a c3d journal: the table '" + t.name + "' is missing");
}

std::unique_ptr<Db> copy_to_memory(Db& file, const std::string& path) {
  auto mem = std::make_unique<Db>(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_MEMORY);
  sqlite3_backup* b = sqlite3_backup_init(mem->get(), "main", file.get(), "main");
  if (!b) mem->fail(SQLITE_ERROR, path + ": copying the journal to upgrade it");
  const int rc = sqlite3_backup_step(b, -1);
  sqlite3_backup_finish(b);
  if (rc != SQLITE_DONE) mem->fail(rc, path + ": copying the journal to upgrade it");
  return mem;
}

}  // namespace

void create_schema(Db& db, const std::string& digest_algorithm) {
  Transaction tx(db, "BEGIN IMMEDIATE");
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  for (const auto& t : kTables) db.exec(t.sql);
  Stmt v(db, "INSERT INTO schema_version (version) VALUES (?1)");
  v.bind(1, int64_t{kSchemaVersion}).run();
  Stmt m(db, "INSERT INTO meta (name, value) VALUES (?1, ?2)");
  m.bind_text(1, "digest").bind_text(2, digest_algorithm).run();
  tx.commit();
}

void open_schema(std::unique_ptr<Db>& handle, const std::string& path, bool writable) {
  Db& db = *handle;
  int64_t app = 0;
  try {
    app = db.query_int("PRAGMA application_id");
  } catch (const JournalError& e) {
    throw JournalError(path + ": not a c3d journal (" + e.what() + ")", e.code());
  }
  if (app != kApplicationId)
    throw JournalError(path + ": not a c3d journal (a SQLite file of another application)");
  // The version table's definition never changes between versions; it is
  // checked before it is read, so that a view or trigger cannot stand in.
  {
    Stmt t(db, "SELECT sql FROM sqlite_master WHERE name = 'schema_version' AND type = 'table'");
    if (!t.step() || t.is_null(0) || t.text(0, "the schema version table") != kTables[0].sql)
      throw JournalError(path + ": not a c3d journal: it has no schema version");
    t.reset();
  }
  int64_t version = 0;
  {
    Stmt s(db, "SELECT version FROM schema_version");
    if (!s.step()) throw JournalError(path + ": not a c3d journal: it has no schema version");
    version = s.int64(0, "the schema version");
    if (s.step()) throw JournalError(path + ": not a c3d journal: it has two schema versions");
  }
  if (version > kSchemaVersion)
    throw JournalError(path + ": this journal has schema version " + std::to_string(version) +
                       ", newer than this build of c3d reads (" + std::to_string(kSchemaVersion) +
                       "): use a newer c3d");
  if (version < 1)
    throw JournalError(path + ": not a c3d journal: schema version " + std::to_string(version));
  if (version < kSchemaVersion) {
    // A reader never changes the file: it upgrades a copy in memory.
    if (!writable) handle = copy_to_memory(db, path);
    migrate(*handle, path, static_cast<int>(version));
  }
  check_objects(*handle, path);
}

}  // namespace c3d::journal::sqlite
