// Grading under the class key: a session a recorder signed grades; each way a
// student could forge one is refused with its reason (re-imported without the
// key, edited with a recomputed SHA-256 chain, signed with another key,
// spliced from two sessions, synthesized, renamed in its header, edited,
// truncated), and the result, the summary and the gradebook say so.
#include <gtest/gtest.h>

#include <fstream>

#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/grader/batch.h"
#include "c3d/grader/gradebook.h"
#include "c3d/grader/html_report.h"
#include "c3d/grader/grading.h"
#include "c3d/grader/result_output.h"
#include "c3d/grader/session_verification.h"
#include "c3d/sim/synth/synthesize.h"
#include "grader_test_support.h"
#include "integrity_test_support.h"
#include "journal_test_support.h"

namespace c3d::grader {
namespace {

using journal_test::RawDb;

const std::vector<std::string> kAnswer = {
    R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})",
    R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})",
    R"({"op": "curvature_radius", "id": "rho", "curve": "h", "point": "P"})"};

class SessionVerificationTest : public ::testing::Test {
 protected:
  SessionVerificationTest() : prep(prepare_exercise(parse_exercise(test::helix_exercise_json()))) {}
  /// A session signed with the class key by a recorder.
  std::string signed_session(const std::string& name, const std::vector<std::string>& answer = kAnswer) {
    const std::string path = dir.file(name + ".sqlite");
    test::write_journal(path, prep.exercise, name, answer, test::kClassKey);
    return path;
  }
  SessionVerification verify(const std::string& path) { return verify_session(path, test::kClassKey); }
  SessionResult grade(const std::string& path) { return grade_verified_session(prep, path, test::kClassKey); }

  test::TempDir dir;
  PreparedExercise prep;
};

/// The number of given commands: the answer's first command is record (this).
std::size_t given_count(const PreparedExercise& p) { return p.exercise.given.size(); }

TEST_F(SessionVerificationTest, ASignedRecordedSessionVerifiesAndGradesWithItsProvenance) {
  const std::string path = signed_session("ann");
  const auto v = verify(path);
  ASSERT_EQ(v.status, VerificationStatus::Verified) << v.message;
  ASSERT_TRUE(v.provenance);
  EXPECT_EQ(v.provenance->recorder, journal::recorder_name("c3d-ar run"));
  EXPECT_EQ(v.provenance->place, "room 2.14");
  EXPECT_EQ(v.provenance->student, "ann");
  EXPECT_EQ(v.provenance->start_time, "2026-12-18T09:15:00Z");
  const auto r = grade(path);
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.student, "ann");
  EXPECT_DOUBLE_EQ(r.score, 20);
  EXPECT_TRUE(r.verification.verified());
}

TEST_F(SessionVerificationTest, AReimportWithoutTheKeyIsNotSignedAndNotGraded) {
  const std::string path = dir.file("reimported.sqlite");
  test::reimport(signed_session("ann"), path, std::nullopt);
  const auto r = grade(path);
  EXPECT_FALSE(r.graded);
  EXPECT_EQ(r.verification.status, VerificationStatus::NotSigned) << r.verification.message;
  EXPECT_NE(r.error.find("it is not signed"), std::string::npos) << r.error;
  EXPECT_EQ(r.student, "ann");  // as the header claims
  EXPECT_EQ(r.score, 0);
  ASSERT_EQ(r.tasks.size(), 3u);
  for (const auto& t : r.tasks) EXPECT_EQ(t.status, TaskStatus::Missing);
}

TEST_F(SessionVerificationTest, AnEditedCommandWithARecomputedSha256ChainIsNotSigned) {
  // The student's edit, then a chain anyone can compute: a wrong circle made right.
  const std::string path = dir.file("edited.sqlite");
  test::write_journal(path, prep.exercise, "ann", kAnswer, std::nullopt);
  const auto v = verify(path);
  EXPECT_EQ(v.status, VerificationStatus::NotSigned);
  EXPECT_NE(v.message.find("sha-256"), std::string::npos) << v.message;
  // Without the key the same session grades: the grader cannot tell.
  EXPECT_TRUE(grade_session(prep, path).graded);
}

TEST_F(SessionVerificationTest, AnEditedCommandInASignedJournalIsRefusedAtItsRecord) {
  const std::string path = signed_session("ann", {R"({"op": "tangent", "id": "k", "curve": "h", "point": "P"})",
                                                  R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})"});
  const std::size_t edited = given_count(prep);  // the first answer command
  {
    RawDb db(path);
    db.exec("UPDATE commands SET command = '{\"op\":\"curvature_circle\",\"id\":\"k\",\"curve\":\"h\",\"point\":\"P\"}'"
            " WHERE idx = " + std::to_string(edited));
  }
  const auto r = grade(path);
  EXPECT_FALSE(r.graded);
  EXPECT_EQ(r.verification.status, VerificationStatus::Edited) << r.verification.message;
  ASSERT_TRUE(r.verification.record);
  EXPECT_EQ(*r.verification.record, edited);
  EXPECT_NE(r.error.find("edited after recording, at record " + std::to_string(edited)), std::string::npos) << r.error;
}

TEST_F(SessionVerificationTest, ASessionSignedWithAnotherKeyIsRefusedAsSuch) {
  const std::string path = dir.file("other.sqlite");
  test::write_journal(path, prep.exercise, "ann", kAnswer, test::kOtherKey);
  const auto v = verify(path);
  EXPECT_EQ(v.status, VerificationStatus::OtherKey) << v.message;
  EXPECT_NE(v.message.find("another key"), std::string::npos);
  const journal::SqliteJournalReader reader(path);
  EXPECT_TRUE(key_fits_links(reader, test::kOtherKey) == true);
  EXPECT_TRUE(key_fits_links(reader, test::kClassKey) == false);
}

TEST_F(SessionVerificationTest, ASplicedPairOfSignedSessionsIsRefusedWhereTheSecondBegins) {
  // Ann's first commands, then Bob's correct answers with their own digests
  // and chain links: every record is signed, but not after this predecessor.
  const std::string ann = signed_session("ann", {R"({"op": "tangent", "id": "k", "curve": "h", "point": "P"})",
                                                 R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})",
                                                 R"({"op": "tangent", "id": "rho", "curve": "h", "point": "P"})"});
  const std::string bob = signed_session("bob");
  const std::size_t splice = given_count(prep) + 1;
  {
    RawDb db(ann);
    db.exec("ATTACH '" + bob + "' AS bob");
    db.exec("DELETE FROM commands WHERE idx >= " + std::to_string(splice));
    db.exec("INSERT INTO commands SELECT * FROM bob.commands WHERE idx >= " + std::to_string(splice));
    db.exec("DELETE FROM checkpoints");
    db.exec("DELETE FROM chain");
    db.exec("INSERT INTO chain SELECT * FROM bob.chain");
  }
  const auto v = verify(ann);
  EXPECT_EQ(v.status, VerificationStatus::Edited) << v.message;
  ASSERT_TRUE(v.record);
  EXPECT_EQ(*v.record, splice);
}

TEST_F(SessionVerificationTest, ARenamedHeaderIsRefusedAsAnEditedHeader) {
  const std::string path = signed_session("bob");
  {
    RawDb db(path);
    db.exec("UPDATE header SET fields = replace(fields, '\"bob\"', '\"eve\"')");
  }
  const auto r = grade(path);
  EXPECT_EQ(r.student, "eve");  // what the forged header claims, refused
  EXPECT_FALSE(r.graded);
  EXPECT_EQ(r.verification.status, VerificationStatus::Edited) << r.verification.message;
  EXPECT_FALSE(r.verification.record);
  EXPECT_NE(r.verification.message.find("in its header"), std::string::npos) << r.verification.message;
}

TEST_F(SessionVerificationTest, ATruncatedSessionIsRefusedWhetherItsLinksWereCutOrNot) {
  const std::string cut = signed_session("ann");
  {
    RawDb db(cut);  // the last two records, not the chain's closing link
    db.exec("DELETE FROM checkpoints");
    db.exec("DELETE FROM commands WHERE idx >= (SELECT max(idx) - 1 FROM commands)");
  }
  EXPECT_EQ(verify(cut).status, VerificationStatus::Truncated) << verify(cut).message;
  const std::string unclosed = signed_session("bob");
  {
    RawDb db(unclosed);  // the closing link too: it looks like a recorder that crashed
    db.exec("DELETE FROM chain WHERE closed = 1");
  }
  const auto v = verify(unclosed);
  EXPECT_EQ(v.status, VerificationStatus::Truncated) << v.message;
  EXPECT_NE(v.message.find("not closed"), std::string::npos);
}

TEST_F(SessionVerificationTest, ASignedImportWithoutARecorderIsNotRecorded) {
  const std::string path = dir.file("typed.sqlite");
  test::write_journal(path, prep.exercise, "ann", kAnswer, test::kClassKey, /*recorded=*/false);
  const auto v = verify(path);
  EXPECT_EQ(v.status, VerificationStatus::NotRecorded) << v.message;
}

TEST_F(SessionVerificationTest, ASynthesizedSessionIsRefusedSignedOrNot) {
  std::istringstream script(
      "{\"op\": \"point\", \"id\": \"A\", \"at\": [0.1, 0.02, 0.0]}\n"
      "{\"op\": \"point\", \"id\": \"B\", \"at\": [0.2, 0.05, 0.0]}\n");
  const auto s = sim::synth::parse_script(script, "two-points");
  sim::synth::SynthOptions o;
  o.header_extra["student"] = "ann";
  const std::string synthesized = dir.file("synth.sqlite");
  sim::synth::synthesize_to_file(s, o, synthesized);
  const auto v = verify(synthesized);
  EXPECT_EQ(v.status, VerificationStatus::Synthesized) << v.message;
  EXPECT_NE(v.message.find("c3d-sim synth"), std::string::npos);
  // Even a holder of the key who imports it does not make it a recording.
  const std::string imported = dir.file("synth-signed.sqlite");
  test::reimport(synthesized, imported, test::kClassKey);
  EXPECT_EQ(verify(imported).status, VerificationStatus::Synthesized) << verify(imported).message;
}

TEST_F(SessionVerificationTest, AJsonLinesSessionIsNotSignedAndAFileThatIsNoSessionUnreadable) {
  const std::string jsonl = test::make_session(dir, prep.exercise, "ann", kAnswer);
  EXPECT_EQ(verify(jsonl).status, VerificationStatus::NotSigned);
  test::write_text(dir.file("junk.sqlite"), "SQLite format 3 and nothing else");
  EXPECT_EQ(verify(dir.file("junk.sqlite")).status, VerificationStatus::Unreadable);
}

TEST_F(SessionVerificationTest, ABatchWithAKeyGradesOnlyVerifiedSessionsAndSaysSoInEveryOutput) {
  const std::string good = signed_session("ann");
  const std::string forged = dir.file("bob.sqlite");
  test::write_journal(forged, prep.exercise, "bob", kAnswer, std::nullopt);
  BatchOptions options;
  options.key = test::kClassKey;
  const auto results = grade_batch(prep, {good, forged}, options);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_TRUE(results[0].graded);
  EXPECT_FALSE(results[1].graded);
  const auto j = results_to_json(prep.exercise, results);
  EXPECT_EQ(j["sessions"][0]["verification"]["status"], "verified");
  EXPECT_EQ(j["sessions"][0]["verification"]["place"], "room 2.14");
  EXPECT_EQ(j["sessions"][1]["verification"]["status"], "not signed");
  EXPECT_EQ(j["summary"]["signatures"]["verified"], 1);
  EXPECT_EQ(j["summary"]["signatures"]["not_verified"], 1);
  const std::string text = results_to_text(prep.exercise, results);
  EXPECT_NE(text.find("signatures: 1 of 2 sessions verified under the class key; 1 not graded"), std::string::npos)
      << text;
  EXPECT_NE(text.find("NOT VERIFIED: not signed"), std::string::npos) << text;

  // Without a key nothing is checked, and the summary says so.
  const auto unchecked = grade_batch(prep, {good, forged});
  EXPECT_TRUE(unchecked[1].graded);
  EXPECT_EQ(unchecked[1].verification.status, VerificationStatus::NotChecked);
  EXPECT_NE(results_to_text(prep.exercise, unchecked).find("signatures: not checked"), std::string::npos);

  // The gradebook keeps whether and how each grading's session was verified.
  const std::string db = dir.file("book.sqlite");
  {
    Gradebook book(db);
    book.record(prep.exercise, results);
  }
  const auto entries = Gradebook(db).overview();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].student, "ann");
  EXPECT_EQ(entries[0].verification, "verified");
  EXPECT_EQ(entries[1].verification, "not signed");
  EXPECT_NE(entries[1].verification_message.find("not signed"), std::string::npos);
  write_gradebook_report(db, dir.file("book-report"));
  const std::string page = test::read_text(dir.file("book-report") + "/index.html");
  EXPECT_NE(page.find("signed: verified"), std::string::npos);
  EXPECT_NE(page.find("NOT VERIFIED: not signed"), std::string::npos);

  // The class report shows each session's verification in the student's row.
  ReportOptions no_pictures;
  no_pictures.pictures = false;
  write_html_report(dir.file("class-report"), prep, results, std::vector<std::shared_ptr<Construction>>(results.size()),
                    no_pictures);
  const std::string index = test::read_text(dir.file("class-report") + "/index.html");
  const auto row_of = [&](const std::string& student) {
    const auto at = index.find(">" + student + "<");
    return at == std::string::npos ? std::string() : index.substr(at, index.find("</tr>", at) - at);
  };
  EXPECT_NE(row_of("ann").find("signed: verified"), std::string::npos) << index;
  EXPECT_NE(row_of("bob").find("NOT VERIFIED: not signed"), std::string::npos) << index;
}

TEST_F(SessionVerificationTest, TheCliRefusesUnsignedSessionsWithExitThreeUnderRequireSigned) {
  const std::string exercise = dir.file("ex.json");
  test::write_text(exercise, test::helix_exercise_json().dump());
  const std::string key = dir.file("class.key");
  test::write_text(key, test::kClassKey + "\n");
  const std::string good = signed_session("ann");
  const std::string forged = dir.file("bob.sqlite");
  test::reimport(signed_session("bob-original"), forged, std::nullopt);
  const std::string json = dir.file("out.json");
  const auto all = test::run(test::c3d_grade() + " " + exercise + " " + good + " " + forged + " --key-file " + key +
                             " --require-signed --json " + json);
  EXPECT_EQ(all.exit_code, 3) << all.out << all.err;
  EXPECT_NE(all.out.find("NOT GRADED: it is not signed"), std::string::npos) << all.out;
  const auto j = nlohmann::json::parse(test::read_text(json));
  EXPECT_EQ(j["sessions"][1]["verification"]["status"], "not signed");
  const auto only_good = test::run(test::c3d_grade() + " " + exercise + " " + good + " --key-file " + key +
                                   " --require-signed");
  EXPECT_EQ(only_good.exit_code, 0) << only_good.out << only_good.err;
  EXPECT_NE(only_good.out.find("signed: verified"), std::string::npos) << only_good.out;
  const auto no_key = test::run(test::c3d_grade() + " " + exercise + " " + good + " --require-signed");
  EXPECT_EQ(no_key.exit_code, 2) << "--require-signed needs --key-file";
  const auto missing = test::run(test::c3d_grade() + " " + exercise + " " + good + " --key-file " + dir.file("none"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace c3d::grader
