// Copies among the sessions of one exercise: the same file under another
// name, the same samples replayed with a shifted clock, and commands copied
// with their numbers rounded are found, with what they share; two students
// who build the same construction on their own are not.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/grader/copy_detection.h"
#include "c3d/sim/synth/synthesize.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

/// Two points placed by hand and the line through them: the same
/// construction for every student, at each student's own points.
std::string line_script(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  auto point = [](const char* id, const std::array<double, 3>& p) {
    return nlohmann::json{{"op", "point"}, {"id", id}, {"at", {p[0], p[1], p[2]}}}.dump() + "\n";
  };
  return point("A", a) + point("B", b) + R"({"op": "line", "id": "l", "through": ["A", "B"]})" + "\n";
}

/// A student performing the script with pen, PIP and HMD, with a tracker's noise.
std::string synthesized(const test::TempDir& dir, const std::string& student, const std::string& script,
                        uint64_t seed) {
  std::istringstream in(script);
  sim::synth::SynthOptions o;
  o.seed = seed;
  o.noise.position = 0.0005;
  o.noise.rotation = 0.2;
  o.header_extra["student"] = student;
  const std::string path = dir.file(student + ".sqlite");
  sim::synth::synthesize_to_file(sim::synth::parse_script(in, student), o, path);
  return path;
}

/// The session again under another student's name, every record `shift` seconds later.
std::string shifted_copy(const test::TempDir& dir, const std::string& from, const std::string& student, double shift) {
  const journal::SqliteJournalReader reader(from);
  journal::SessionHeader h = reader.header();
  h.fields["student"] = student;
  const std::string path = dir.file(student + ".sqlite");
  journal::SqliteJournalWriter w(path);
  w.write_header(h);
  reader.for_each(0, [&](std::size_t, const journal::Record& r) {
    journal::Record copy = r;
    std::visit([&](auto& x) { x.t += shift; }, copy);
    w.append(copy);
    return true;
  });
  w.close();
  return path;
}

std::vector<SessionFingerprint> fingerprints(const std::vector<std::string>& paths, const Exercise& ex = {}) {
  std::vector<SessionFingerprint> out;
  for (const auto& p : paths) out.push_back(fingerprint_session(p, ex));
  for (const auto& f : out) EXPECT_TRUE(f.error.empty()) << f.path << ": " << f.error;
  return out;
}

const std::string kAnn = line_script({0.1137, 0.0214, 0.0031}, {0.2043, 0.0552, 0.0118});
const std::string kBob = line_script({0.1291, -0.0083, 0.0142}, {0.2262, 0.0731, -0.0065});

TEST(CopyDetection, TwoStudentsWhoBuildTheSameConstructionOnTheirOwnAreNotFlagged) {
  test::TempDir dir;
  const auto fp = fingerprints({synthesized(dir, "ann", kAnn, 1), synthesized(dir, "bob", kBob, 2)});
  EXPECT_GT(fp[0].windows.size(), 100u);
  EXPECT_EQ(fp[0].commands.size(), fp[1].commands.size());  // the same operations
  EXPECT_TRUE(find_copies(fp).empty());
}

TEST(CopyDetection, TheSameFileUnderAnotherNameIsFlaggedAsIdenticalWithAllItsSamples) {
  test::TempDir dir;
  const std::string ann = synthesized(dir, "ann", kAnn, 1);
  const std::string bob = synthesized(dir, "bob", kBob, 2);
  const std::string copy = dir.file("carl.sqlite");
  std::filesystem::copy_file(ann, copy);
  const auto fp = fingerprints({ann, bob, copy});
  const auto copies = find_copies(fp);
  ASSERT_EQ(copies.size(), 1u);
  EXPECT_EQ(copies[0].first, 0u);
  EXPECT_EQ(copies[0].second, 2u);
  EXPECT_TRUE(copies[0].identical_file);
  EXPECT_EQ(copies[0].shared_windows, fp[0].windows.size());
  EXPECT_FALSE(copies[0].time_shift);
  EXPECT_NE(copies[0].description.find("identical files"), std::string::npos);
  EXPECT_NE(copies_to_text(fp, copies).find("ann (" + ann + ") and ann (" + copy + ")"), std::string::npos)
      << copies_to_text(fp, copies);
}

TEST(CopyDetection, ASessionReplayedWithAShiftedClockIsFlaggedWithTheShift) {
  test::TempDir dir;
  const std::string ann = synthesized(dir, "ann", kAnn, 1);
  const std::string bob = synthesized(dir, "bob", kBob, 2);
  const std::string eve = shifted_copy(dir, ann, "eve", 7.25);
  const auto fp = fingerprints({ann, bob, eve});
  const auto copies = find_copies(fp);
  ASSERT_EQ(copies.size(), 1u);
  const auto& f = copies[0];
  EXPECT_EQ(f.first, 0u);
  EXPECT_EQ(f.second, 2u);
  EXPECT_FALSE(f.identical_file);
  // Shifted times round their gaps differently only now and then.
  EXPECT_GE(static_cast<double>(f.shared_windows), 0.95 * static_cast<double>(f.windows));
  ASSERT_TRUE(f.time_shift);
  EXPECT_NEAR(*f.time_shift, 7.25, 1e-9);
  EXPECT_NE(f.description.find("shifted by +7.250 s"), std::string::npos) << f.description;
  const auto j = copies_to_json(fp, copies);
  EXPECT_EQ(j[0]["students"][1], "eve");
  EXPECT_NEAR(j[0]["samples"]["time_shift"].get<double>(), 7.25, 1e-9);
}

/// A typed session: four points placed at the student's numbers, a line and a plane on them.
std::vector<std::string> typed_answer(const std::vector<std::array<double, 3>>& points) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    out.push_back(nlohmann::json{{"op", "point"}, {"id", "X" + std::to_string(i)},
                                 {"at", {points[i][0], points[i][1], points[i][2]}}}.dump());
  out.push_back(R"({"op": "line", "id": "g", "through": ["X0", "X1"]})");
  out.push_back(R"({"op": "plane", "id": "e", "through": ["X1", "X2", "X3"]})");
  return out;
}

TEST(CopyDetection, CommandsCopiedWithTheirNumbersRoundedAreFlaggedButTheSameOperationsAtOtherNumbersAreNot) {
  test::TempDir dir;
  const Exercise ex = parse_exercise(test::helix_exercise_json());
  const std::vector<std::array<double, 3>> ann_points{
      {0.13712, 0.04391, 0.0205}, {0.25118, -0.03377, 0.0812}, {0.0671, 0.18243, 0.1134}, {-0.0919, 0.0553, 0.2417}};
  std::vector<std::array<double, 3>> rounded = ann_points, bob_points = ann_points;
  for (auto& p : rounded)
    for (double& v : p) v = std::round(v * 1000) / 1000;
  // Bob's points are his own: within a few centimetres of Ann's, never within millimetres.
  for (std::size_t i = 0; i < bob_points.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) bob_points[i][k] += (i + k) % 2 ? 0.0137 : -0.0211;
  const auto fp = fingerprints({test::make_session(dir, ex, "ann", typed_answer(ann_points)),
                                test::make_session(dir, ex, "bob", typed_answer(bob_points)),
                                test::make_session(dir, ex, "eve", typed_answer(rounded))},
                               ex);
  EXPECT_EQ(fp[0].commands.size(), 6u);  // the given commands are left out
  EXPECT_EQ(fp[0].telling_numbers, 12u);
  const auto copies = find_copies(fp);
  ASSERT_EQ(copies.size(), 1u);
  const auto& f = copies[0];
  EXPECT_EQ(f.first, 0u);
  EXPECT_EQ(f.second, 2u);
  EXPECT_EQ(f.shared_commands, 4u);
  EXPECT_EQ(f.shared_numbers, 12u);
  EXPECT_TRUE(f.rounded);
  EXPECT_NE(f.description.find("4 commands whose 12 of 12 telling numbers agree (some only within rounding)"),
            std::string::npos)
      << f.description;
}

TEST(CopyDetection, TypedRoundValuesAndTheGivenCommandsTellNothing) {
  test::TempDir dir;
  const Exercise ex = parse_exercise(test::helix_exercise_json());
  // Both type the exercise's own numbers: agreement by intent.
  const std::vector<std::array<double, 3>> same{{0.1, 0.2, 0}, {0.25, 0, 0.5}, {1, 2, 3}, {0.3, 0.3, 0.3}};
  auto bob = typed_answer(same);
  std::swap(bob[0], bob[1]);  // typed in another order: not the same records
  const auto fp = fingerprints({test::make_session(dir, ex, "ann", typed_answer(same)),
                                test::make_session(dir, ex, "bob", bob)},
                               ex);
  EXPECT_EQ(fp[0].telling_numbers, 0u);
  EXPECT_TRUE(find_copies(fp).empty());
}

TEST(CopyDetection, TheSameRecordsInAnotherStoreUnderAnotherNameAreFlagged) {
  // A typed session with no telling number, re-imported as a journal and renamed.
  test::TempDir dir;
  const Exercise ex = parse_exercise(test::helix_exercise_json());
  const std::vector<std::string> answer{R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})"};
  const std::string ann = test::make_session(dir, ex, "ann", answer);
  const std::string eve = dir.file("eve.sqlite");
  {
    const auto from = journal::open_journal_reader(ann);
    journal::SessionHeader h = from->header();
    h.fields["student"] = "eve";
    journal::SqliteJournalWriter w(eve);
    w.write_header(h);
    from->for_each(0, [&](std::size_t, const journal::Record& r) {
      w.append(r);
      return true;
    });
    w.close();
  }
  const std::string bob = test::make_session(dir, ex, "bob", {R"({"op": "tangent", "id": "u", "curve": "h", "point": "P"})"});
  const auto fp = fingerprints({ann, bob, eve}, ex);
  const auto copies = find_copies(fp);
  ASSERT_EQ(copies.size(), 1u);
  EXPECT_EQ(copies[0].first, 0u);
  EXPECT_EQ(copies[0].second, 2u);
  EXPECT_FALSE(copies[0].identical_file);
  EXPECT_TRUE(copies[0].identical_records);
  EXPECT_NE(copies[0].description.find("identical records"), std::string::npos);
}

TEST(CopyDetection, AnUnreadableSessionIsComparedWithNothing) {
  test::TempDir dir;
  test::write_text(dir.file("junk.jsonl"), "not a session\n");
  const auto fp = fingerprint_session(dir.file("junk.jsonl"), Exercise{});
  EXPECT_FALSE(fp.error.empty());
  EXPECT_TRUE(find_copies({fp, fp}).empty());
}

}  // namespace
}  // namespace c3d::grader
