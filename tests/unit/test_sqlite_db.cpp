// The SQLite wrapper (c3d::sqlite): every failure is one error carrying
// SQLite's extended result code, whoever's error type the store chose.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "c3d/core/sqlite/sqlite_db.h"
#include "test_helpers.h"

namespace c3d::test {
namespace {

using sql::Db;
using sql::SqliteError;
using sql::Stmt;

/// Runs `f`, expecting it to throw SqliteError; returns the error's code and
/// message.
template <class F>
std::pair<int, std::string> error_of(F&& f) {
  try {
    f();
  } catch (const SqliteError& e) {
    return {e.code(), e.what()};
  }
  ADD_FAILURE() << "no SqliteError";
  return {0, ""};
}

/// A database of one table spread over many pages.
std::string make_database(const TempDir& dir) {
  const std::string path = (dir.path() / "t.sqlite").string();
  Db db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.exec("PRAGMA page_size = 1024; CREATE TABLE t (x BLOB)");
  {
    sql::Transaction tx(db);
    Stmt ins(db, "INSERT INTO t VALUES (?1)");
    const std::string row(300, 'r');
    for (int i = 0; i < 200; ++i) ins.bind_blob(1, row.data(), row.size()).run();
    tx.commit();
  }
  db.close();
  return path;
}

void overwrite(const std::string& path, std::streamoff at, const std::string& bytes) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(at);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(SqliteDb, AFileThatIsNotADatabaseGivesSqliteNotadb) {
  TempDir dir;
  const std::string path = dir.write("x.sqlite", std::string(4096, 'x'));
  Db db(path, SQLITE_OPEN_READONLY);
  const auto [code, what] = error_of([&] { db.query_int("PRAGMA application_id"); });
  EXPECT_EQ(code, SQLITE_NOTADB);
  EXPECT_NE(what.find("file is not a database (SQLite error 26)"), std::string::npos) << what;
}

TEST(SqliteDb, CorruptPagesGiveSqliteCorrupt) {
  TempDir dir;
  const std::string path = make_database(dir);
  {
    Db db(path, SQLITE_OPEN_READONLY);
    EXPECT_EQ(db.query_int("SELECT count(*) FROM t"), 200);
  }
  // The header and the schema page stay; the table's pages become noise.
  std::string noise(8 * 1024, '\0');
  for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<char>(i * 37 + 11);
  overwrite(path, 2 * 1024, noise);
  Db db(path, SQLITE_OPEN_READONLY);
  const auto [code, what] = error_of([&] {
    Stmt s(db, "SELECT sum(length(x)) FROM t");
    while (s.step()) {
    }
  });
  EXPECT_EQ(code & 0xff, SQLITE_CORRUPT) << what;
  EXPECT_NE(what.find("reading or writing the database"), std::string::npos) << what;
}

TEST(SqliteDb, AnotherConnectionsLockGivesSqliteBusy) {
  TempDir dir;
  const std::string path = make_database(dir);
  Db holder(path, SQLITE_OPEN_READWRITE);
  holder.exec("BEGIN EXCLUSIVE");
  Db other(path, SQLITE_OPEN_READWRITE);
  other.set_busy_timeout(0);
  const auto [code, what] = error_of([&] { other.exec("BEGIN IMMEDIATE"); });
  EXPECT_EQ(code & 0xff, SQLITE_BUSY) << what;
  EXPECT_NE(what.find("database is locked"), std::string::npos) << what;
  holder.exec("ROLLBACK");
  EXPECT_NO_THROW(other.exec("BEGIN IMMEDIATE; ROLLBACK"));
}

TEST(SqliteDb, AColumnOfTheWrongTypeIsCorruptionNamedByTheStore) {
  TempDir dir;
  const std::string path = make_database(dir);
  Db db(path, SQLITE_OPEN_READONLY);
  Stmt s(db, "SELECT x FROM t");
  ASSERT_TRUE(s.step());
  const auto [code, what] = error_of([&] { s.int64(0, "a row's x"); });
  EXPECT_EQ(code, SQLITE_CORRUPT);
  EXPECT_EQ(what, "the database is corrupt: a row's x is not an integer");
  EXPECT_EQ(s.blob(0, "a row's x").size(), 300u);
}

struct StoreError : Error {
  StoreError(const std::string& m, int c) : Error(m), code(c) {}
  int code;
};
[[noreturn]] void raise_store_error(const std::string& m, int c) { throw StoreError(m, c); }

TEST(SqliteDb, AStoreChoosesItsErrorTypeAndName) {
  TempDir dir;
  const std::string path = dir.write("x.sqlite", std::string(4096, 'x'));
  Db db(path, SQLITE_OPEN_READONLY, {"the store", &raise_store_error});
  try {
    Stmt s(db, "SELECT 1 FROM sqlite_master");
    s.step();
    FAIL() << "no error";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.code, SQLITE_NOTADB);
  }
  const std::string dir_path = dir.path().string();
  try {
    Db missing(dir_path + "/none/x.sqlite", SQLITE_OPEN_READONLY, {"the store", &raise_store_error});
    FAIL() << "opened a file that does not exist";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.code, SQLITE_CANTOPEN);
    EXPECT_NE(std::string(e.what()).find(dir_path + "/none/x.sqlite: cannot open: "), std::string::npos)
        << e.what();
  }
}

TEST(SqliteDb, ATransactionNotCommittedIsRolledBack) {
  TempDir dir;
  const std::string path = make_database(dir);
  Db db(path, SQLITE_OPEN_READWRITE);
  {
    sql::Transaction tx(db);
    db.exec("DELETE FROM t");
    EXPECT_EQ(db.query_int("SELECT count(*) FROM t"), 0);
  }
  EXPECT_EQ(db.query_int("SELECT count(*) FROM t"), 200);
  {
    sql::Transaction tx(db);
    db.exec("DELETE FROM t WHERE rowid > 150");
    tx.commit();
  }
  EXPECT_EQ(db.query_int("SELECT count(*) FROM t"), 150);
  EXPECT_EQ(db.last_insert_rowid(), 0);  // nothing inserted on this connection
}

}  // namespace
}  // namespace c3d::test
