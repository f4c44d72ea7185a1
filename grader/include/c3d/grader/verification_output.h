#pragma once
// How a session's verification (session_verification.h) is shown: in the
// JSON result, the terminal summary, the HTML report and the gradebook.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/grader/grade_result.h"

namespace c3d::grader {

/// {"status": "verified", "message": ..., ["record": N], ["recorder", "place", "student", "start_time"]}.
nlohmann::ordered_json verification_to_json(const SessionVerification& v);

/// The short mark beside a student's name: "signed: verified", "NOT VERIFIED: edited", "" when not checked.
std::string verification_mark(const SessionVerification& v);

/// The summary's line on signatures: how many sessions verified and how
/// many did not, or that signatures were not checked (no class key).
std::string signatures_summary(const std::vector<SessionResult>& results);

/// Counts for the JSON summary: {"checked": bool, "verified": N, "not_verified": N}.
nlohmann::ordered_json signatures_to_json(const std::vector<SessionResult>& results);

}  // namespace c3d::grader
