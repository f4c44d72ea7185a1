#pragma once
// RAII wrappers of a SQLite connection, a prepared statement and a
// transaction (target c3d::sqlite, namespace c3d::sql). Every failure is one thrown error carrying
// SQLite's extended result code (SQLITE_BUSY, SQLITE_CORRUPT, ...). Column
// readers check the stored type, because a file on disk is untrusted input and
// SQLite's columns are dynamically typed. The store that owns a connection
// (the journal, the gradebook) chooses, through ErrorPolicy, the name its
// messages give the file and the error type its users catch.
#include <cstdint>
#include <string>
#include <string_view>

#include <sqlite3.h>

#include "c3d/core/errors.h"

namespace c3d::sql {

/// The default error of a connection: a message and SQLite's extended result
/// code (0 for a failure this wrapper found that SQLite did not report).
class SqliteError : public Error {
 public:
  SqliteError(const std::string& message, int code) : Error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

/// How a connection reports its failures. `subject` names the file in messages
/// ("the journal is corrupt: ..."); `raise` throws the store's own error type
/// with the message and the code (nullptr: SqliteError).
struct ErrorPolicy {
  const char* subject = "the database";
  void (*raise)(const std::string& message, int code) = nullptr;
};

class Db {
 public:
  /// Opens `path` with sqlite3_open_v2 `flags` (SQLITE_OPEN_EXRESCODE is
  /// added). A connection that meets another's lock waits up to five seconds.
  Db(const std::string& path, int flags, ErrorPolicy policy = {});
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  sqlite3* get() const { return db_; }
  const ErrorPolicy& policy() const { return policy_; }
  /// Runs fixed SQL text (schema, pragmas: never data) statement by statement,
  /// each prepared, stepped to the end and finalized.
  void exec(std::string_view sql);
  /// The single integer result of a fixed query (a pragma).
  int64_t query_int(const char* sql);
  /// The rowid of the last row this connection inserted.
  int64_t last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
  /// How long a statement waits for another connection's lock (milliseconds).
  void set_busy_timeout(int ms);
  /// Closes now; throws if SQLite cannot (the destructor closes quietly).
  void close();

  /// Throws the policy's error: "`what`: SQLite's message (SQLite error N)",
  /// with the connection's extended code (or `rc` when it has none).
  [[noreturn]] void fail(int rc, const std::string& what) const;
  /// Throws the policy's error with this message and code.
  [[noreturn]] void raise(const std::string& message, int code) const;

 private:
  sqlite3* db_ = nullptr;
  ErrorPolicy policy_;
};

class Stmt {
 public:
  Stmt(const Db& db, const char* sql);
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& bind(int i, int64_t v);
  Stmt& bind(int i, double v);
  Stmt& bind_text(int i, std::string_view v);
  Stmt& bind_blob(int i, const void* data, std::size_t n);
  Stmt& bind_null(int i);

  /// true: a row is ready; false: done (the statement is then reset).
  bool step();
  /// Steps a statement that returns no rows, then resets it.
  void run();
  /// Resets and clears the bindings.
  void reset();

  int column_type(int col) const { return sqlite3_column_type(s_, col); }
  bool is_null(int col) const { return column_type(col) == SQLITE_NULL; }
  /// Throw (code SQLITE_CORRUPT) naming `what` if the column does not hold
  /// that type.
  int64_t int64(int col, const char* what) const;
  double real(int col, const char* what) const;
  std::string_view text(int col, const char* what) const;
  std::string_view blob(int col, const char* what) const;

 private:
  [[noreturn]] void wrong_type(const char* what, const char* expected) const;

  const Db& db_;
  sqlite3_stmt* s_ = nullptr;
};

/// BEGIN on construction, ROLLBACK on destruction unless commit() was called.
class Transaction {
 public:
  Transaction(Db& db, const char* begin = "BEGIN");
  ~Transaction();
  void commit();

 private:
  Db& db_;
  bool open_;
};

}  // namespace c3d::sql
