#pragma once
// Internal: RAII wrappers of a SQLite connection and a prepared statement.
// Every failure becomes one JournalError carrying SQLite's extended result
// code. Column readers check the stored type, because a journal is untrusted
// input and SQLite's columns are dynamically typed.
#include <cstdint>
#include <string>
#include <string_view>

#include <sqlite3.h>

#include "c3d/core/journal/journal_store.h"

namespace c3d::journal::sqlite {

[[noreturn]] void throw_error(sqlite3* db, int rc, const std::string& what);

class Db {
 public:
  /// Opens `path` with sqlite3_open_v2 `flags` (SQLITE_OPEN_EXRESCODE is added).
  Db(const std::string& path, int flags);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  sqlite3* get() const { return db_; }
  /// Runs fixed SQL text (schema, pragmas: never data) statement by statement,
  /// each prepared, stepped to the end and finalized.
  void exec(std::string_view sql);
  /// The single integer result of a fixed query (a pragma).
  int64_t query_int(const char* sql);
  /// Closes now; throws if SQLite cannot (the destructor closes quietly).
  void close();

 private:
  sqlite3* db_ = nullptr;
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
  /// Throw JournalError naming `what` if the column does not hold that type.
  int64_t int64(int col, const char* what) const;
  double real(int col, const char* what) const;
  std::string_view text(int col, const char* what) const;
  std::string_view blob(int col, const char* what) const;

 private:
  sqlite3* db_;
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

}  // namespace c3d::journal::sqlite
