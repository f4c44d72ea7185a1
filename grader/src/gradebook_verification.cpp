#include "gradebook_verification.h"

namespace c3d::grader {

namespace {

void bind_text_or_null(sql::Stmt& s, int i, const std::string* v) {
  if (v)
    s.bind_text(i, *v);
  else
    s.bind_null(i);
}

}  // namespace

void create_verification_table(sql::Db& db) {
  db.exec(
      "CREATE TABLE IF NOT EXISTS attempt_verifications (attempt_id INTEGER PRIMARY KEY "
      "REFERENCES attempts(id), status TEXT NOT NULL, record INTEGER, message TEXT NOT NULL, "
      "recorder TEXT, place TEXT, start_time TEXT)");
}

void record_verification(const sql::Db& db, int64_t attempt, const SessionVerification& v) {
  sql::Stmt s(db, "INSERT INTO attempt_verifications VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  s.bind(1, attempt).bind_text(2, verification_name(v.status));
  if (v.record)
    s.bind(3, static_cast<int64_t>(*v.record));
  else
    s.bind_null(3);
  s.bind_text(4, v.message);
  const auto& p = v.provenance;
  bind_text_or_null(s, 5, p ? &p->recorder : nullptr);
  bind_text_or_null(s, 6, p ? &p->place : nullptr);
  bind_text_or_null(s, 7, p ? &p->start_time : nullptr);
  s.run();
}

StoredVerification verification_of(const sql::Db& db, int64_t attempt) {
  sql::Stmt s(db, "SELECT status, message FROM attempt_verifications WHERE attempt_id = ?1");
  s.bind(1, attempt);
  StoredVerification v;
  if (s.step()) {
    v.status = s.text(0, "a verification's status");
    v.message = s.text(1, "a verification's message");
    s.reset();
  }
  return v;
}

}  // namespace c3d::grader
