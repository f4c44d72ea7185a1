#pragma once
// The gradebook's record of how each attempt's session was verified
// (docs/grader.md "Gradebook"): table attempt_verifications, one row per
// attempt. Gradebooks written before it have no rows for their attempts.
#include <cstdint>
#include <string>

#include "c3d/core/sqlite/sqlite_db.h"
#include "c3d/grader/session_verification.h"

namespace c3d::grader {

/// Creates the table if it is not there. Throws the connection's error.
void create_verification_table(sql::Db& db);
/// Stores the verification of an attempt. Throws the connection's error.
void record_verification(const sql::Db& db, int64_t attempt, const SessionVerification& v);

struct StoredVerification {
  std::string status;   // verification_name(), or "" when the attempt has no row
  std::string message;
};
StoredVerification verification_of(const sql::Db& db, int64_t attempt);

}  // namespace c3d::grader
