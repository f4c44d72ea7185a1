#include "gradebook_verification.h"

#include <sqlite3.h>

#include <memory>

#include "c3d/grader/gradebook.h"

namespace c3d::grader {

namespace {

using StatementPtr = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

GradebookError error(sqlite3* db) { return GradebookError(std::string("gradebook: ") + sqlite3_errmsg(db)); }

StatementPtr prepare(sqlite3* db, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) throw error(db);
  return {s, &sqlite3_finalize};
}

void bind_text(sqlite3* db, sqlite3_stmt* s, int i, const std::string* v) {
  const int rc = v ? sqlite3_bind_text(s, i, v->data(), static_cast<int>(v->size()), SQLITE_TRANSIENT)
                   : sqlite3_bind_null(s, i);
  if (rc != SQLITE_OK) throw error(db);
}

std::string column_text(sqlite3_stmt* s, int c) {
  const auto* p = sqlite3_column_text(s, c);
  return p ? reinterpret_cast<const char*>(p) : "";
}

}  // namespace

void create_verification_table(sqlite3* db) {
  char* err = nullptr;
  if (sqlite3_exec(db,
                   "CREATE TABLE IF NOT EXISTS attempt_verifications (attempt_id INTEGER PRIMARY KEY "
                   "REFERENCES attempts(id), status TEXT NOT NULL, record INTEGER, message TEXT NOT NULL, "
                   "recorder TEXT, place TEXT, start_time TEXT)",
                   nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string m = err ? err : "error";
    sqlite3_free(err);
    throw GradebookError("gradebook: " + m);
  }
}

void record_verification(sqlite3* db, int64_t attempt, const SessionVerification& v) {
  auto s = prepare(db, "INSERT INTO attempt_verifications VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  const std::string status(verification_name(v.status));
  if (sqlite3_bind_int64(s.get(), 1, attempt) != SQLITE_OK) throw error(db);
  bind_text(db, s.get(), 2, &status);
  if ((v.record ? sqlite3_bind_int64(s.get(), 3, static_cast<sqlite3_int64>(*v.record)) : sqlite3_bind_null(s.get(), 3)) !=
      SQLITE_OK)
    throw error(db);
  bind_text(db, s.get(), 4, &v.message);
  const auto& p = v.provenance;
  bind_text(db, s.get(), 5, p ? &p->recorder : nullptr);
  bind_text(db, s.get(), 6, p ? &p->place : nullptr);
  bind_text(db, s.get(), 7, p ? &p->start_time : nullptr);
  if (sqlite3_step(s.get()) != SQLITE_DONE) throw error(db);
}

StoredVerification verification_of(sqlite3* db, int64_t attempt) {
  auto s = prepare(db, "SELECT status, message FROM attempt_verifications WHERE attempt_id = ?1");
  if (sqlite3_bind_int64(s.get(), 1, attempt) != SQLITE_OK) throw error(db);
  StoredVerification v;
  const int rc = sqlite3_step(s.get());
  if (rc == SQLITE_ROW) {
    v.status = column_text(s.get(), 0);
    v.message = column_text(s.get(), 1);
  } else if (rc != SQLITE_DONE) {
    throw error(db);
  }
  return v;
}

}  // namespace c3d::grader
