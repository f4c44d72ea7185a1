#include "c3d/core/sqlite/sqlite_db.h"

namespace c3d::sql {

namespace {

std::string with_code(const std::string& what, const char* msg, int code) {
  return what + ": " + (msg ? msg : "unknown error") + " (SQLite error " + std::to_string(code) + ")";
}

}  // namespace

void Db::raise(const std::string& message, int code) const {
  if (policy_.raise) policy_.raise(message, code);
  throw SqliteError(message, code);
}

void Db::fail(int rc, const std::string& what) const {
  const int code = db_ ? sqlite3_extended_errcode(db_) : rc;
  const char* msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
  raise(with_code(what, msg, code), code ? code : rc);
}

Db::Db(const std::string& path, int flags, ErrorPolicy policy) : policy_(policy) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_EXRESCODE, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    const int code = db_ ? sqlite3_extended_errcode(db_) : rc;
    sqlite3_close(db_);
    db_ = nullptr;
    raise(with_code(path + ": cannot open", msg.c_str(), code), code);
  }
  // A file being written is read at the same time (the classroom's live
  // grading and exports): a connection that meets another's lock waits for it
  // rather than failing, and a writer never stops over a reader.
  sqlite3_busy_timeout(db_, 5000);
}

Db::~Db() {
  if (db_) sqlite3_close_v2(db_);
}

void Db::set_busy_timeout(int ms) { sqlite3_busy_timeout(db_, ms); }

void Db::close() {
  if (!db_) return;
  const int rc = sqlite3_close(db_);
  if (rc != SQLITE_OK) fail(rc, std::string("closing ") + policy_.subject);
  db_ = nullptr;
}

void Db::exec(std::string_view sql) {
  const char* p = sql.data();
  const char* end = sql.data() + sql.size();
  while (p < end) {
    sqlite3_stmt* s = nullptr;
    const char* tail = nullptr;
    int rc = sqlite3_prepare_v2(db_, p, static_cast<int>(end - p), &s, &tail);
    if (rc != SQLITE_OK) fail(rc, "preparing SQL");
    if (!s) break;  // only whitespace or comments left
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    }
    sqlite3_finalize(s);
    if (rc != SQLITE_DONE) fail(rc, "running SQL");
    p = tail;
  }
}

int64_t Db::query_int(const char* sql) {
  Stmt s(*this, sql);
  if (!s.step()) raise(std::string("no result from ") + sql, 0);
  const int64_t v = s.int64(0, sql);
  s.reset();
  return v;
}

Stmt::Stmt(const Db& db, const char* sql) : db_(db) {
  const int rc = sqlite3_prepare_v3(db_.get(), sql, -1, SQLITE_PREPARE_PERSISTENT, &s_, nullptr);
  if (rc != SQLITE_OK) db_.fail(rc, "preparing a statement");
}

Stmt::~Stmt() { sqlite3_finalize(s_); }

Stmt& Stmt::bind(int i, int64_t v) {
  if (int rc = sqlite3_bind_int64(s_, i, v); rc != SQLITE_OK) db_.fail(rc, "binding");
  return *this;
}
Stmt& Stmt::bind(int i, double v) {
  if (int rc = sqlite3_bind_double(s_, i, v); rc != SQLITE_OK) db_.fail(rc, "binding");
  return *this;
}
Stmt& Stmt::bind_text(int i, std::string_view v) {
  if (int rc = sqlite3_bind_text64(s_, i, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
      rc != SQLITE_OK)
    db_.fail(rc, "binding");
  return *this;
}
Stmt& Stmt::bind_blob(int i, const void* data, std::size_t n) {
  // A zero-length blob must not bind as NULL.
  static const char empty = 0;
  if (int rc = sqlite3_bind_blob64(s_, i, n ? data : &empty, n, SQLITE_TRANSIENT); rc != SQLITE_OK)
    db_.fail(rc, "binding");
  return *this;
}
Stmt& Stmt::bind_null(int i) {
  if (int rc = sqlite3_bind_null(s_, i); rc != SQLITE_OK) db_.fail(rc, "binding");
  return *this;
}

bool Stmt::step() {
  const int rc = sqlite3_step(s_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) {
    sqlite3_reset(s_);
    return false;
  }
  sqlite3_reset(s_);
  db_.fail(rc, std::string("reading or writing ") + db_.policy().subject);
}

void Stmt::run() {
  if (step()) {
    sqlite3_reset(s_);
    db_.raise("internal: a statement without results returned a row", 0);
  }
  sqlite3_clear_bindings(s_);
}

void Stmt::reset() {
  sqlite3_reset(s_);
  sqlite3_clear_bindings(s_);
}

void Stmt::wrong_type(const char* what, const char* expected) const {
  db_.raise(std::string(db_.policy().subject) + " is corrupt: " + what + " is not " + expected,
            SQLITE_CORRUPT);
}

int64_t Stmt::int64(int col, const char* what) const {
  if (column_type(col) != SQLITE_INTEGER) wrong_type(what, "an integer");
  return sqlite3_column_int64(s_, col);
}
double Stmt::real(int col, const char* what) const {
  const int t = column_type(col);
  if (t != SQLITE_FLOAT && t != SQLITE_INTEGER) wrong_type(what, "a number");
  return sqlite3_column_double(s_, col);
}
std::string_view Stmt::text(int col, const char* what) const {
  if (column_type(col) != SQLITE_TEXT) wrong_type(what, "text");
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s_, col));
  return {p ? p : "", static_cast<std::size_t>(sqlite3_column_bytes(s_, col))};
}
std::string_view Stmt::blob(int col, const char* what) const {
  if (column_type(col) != SQLITE_BLOB) wrong_type(what, "a blob");
  const auto* p = static_cast<const char*>(sqlite3_column_blob(s_, col));
  return {p ? p : "", static_cast<std::size_t>(sqlite3_column_bytes(s_, col))};
}

Transaction::Transaction(Db& db, const char* begin) : db_(db), open_(true) { db_.exec(begin); }
Transaction::~Transaction() {
  if (open_) {
    try {
      db_.exec("ROLLBACK");
    } catch (const Error&) {
      // Already unwinding from the failure that matters; a rollback that
      // fails (the transaction already ended) has nothing to add.
    }
  }
}
void Transaction::commit() {
  db_.exec("COMMIT");
  open_ = false;
}

}  // namespace c3d::sql
