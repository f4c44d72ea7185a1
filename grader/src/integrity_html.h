#pragma once
// The report's view of grading integrity: whether each session verified
// under the class key, and the pairs of sessions that share beyond chance.
#include <string>
#include <vector>

#include "c3d/grader/copy_detection.h"
#include "c3d/grader/grade_result.h"

namespace c3d::grader {

/// Beside a student's name in the class table: the verification mark and a
/// link to each pair the session is part of ("" when there is neither).
std::string integrity_marks_html(const std::vector<SessionResult>& results, std::size_t index,
                                 const std::vector<CopyFinding>& copies);

/// Under the class table: the signatures' summary and the list of pairs.
std::string integrity_section_html(const std::vector<SessionResult>& results, const std::vector<CopyFinding>& copies);

/// On a student's page: how the session was verified and whom it shares with.
std::string student_integrity_html(const std::vector<SessionResult>& results, std::size_t index,
                                   const std::vector<CopyFinding>& copies);

}  // namespace c3d::grader
