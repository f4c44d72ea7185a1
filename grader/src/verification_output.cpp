#include "c3d/grader/verification_output.h"

namespace c3d::grader {

namespace {

bool checked(const SessionVerification& v) { return v.status != VerificationStatus::NotChecked; }

struct Counts {
  std::size_t checked = 0, verified = 0;
};

Counts count(const std::vector<SessionResult>& results) {
  Counts c;
  for (const auto& r : results) {
    c.checked += checked(r.verification);
    c.verified += r.verification.verified();
  }
  return c;
}

}  // namespace

nlohmann::ordered_json verification_to_json(const SessionVerification& v) {
  nlohmann::ordered_json j;
  j["status"] = std::string(verification_name(v.status));
  j["message"] = v.message;
  if (v.record) j["record"] = *v.record;
  if (v.provenance) {
    j["recorder"] = v.provenance->recorder;
    j["place"] = v.provenance->place;
    if (v.provenance->student) j["student"] = *v.provenance->student;
    j["start_time"] = v.provenance->start_time;
  }
  return j;
}

std::string verification_mark(const SessionVerification& v) {
  if (!checked(v)) return "";
  if (v.verified()) return "signed: verified";
  return "NOT VERIFIED: " + std::string(verification_name(v.status));
}

std::string signatures_summary(const std::vector<SessionResult>& results) {
  const Counts c = count(results);
  if (c.checked == 0) return "signatures: not checked (no class key given: --key-file)";
  std::string s = "signatures: " + std::to_string(c.verified) + " of " + std::to_string(results.size()) +
                  " session" + (results.size() == 1 ? "" : "s") + " verified under the class key";
  if (c.verified < results.size()) s += "; " + std::to_string(results.size() - c.verified) + " not graded";
  return s;
}

nlohmann::ordered_json signatures_to_json(const std::vector<SessionResult>& results) {
  const Counts c = count(results);
  return {{"checked", c.checked > 0}, {"verified", c.verified}, {"not_verified", c.checked - c.verified}};
}

}  // namespace c3d::grader
