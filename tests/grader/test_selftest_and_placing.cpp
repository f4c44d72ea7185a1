// The exercise self-test on every bundled exercise (constructed: correct,
// placed by eye: static, performed with pen and PIP: correct), and placing
// by eye reproduces each kind's fields.
#include <gtest/gtest.h>

#include "c3d/core/construction.h"
#include "c3d/core/scene_reader.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/grader/place_by_eye.h"
#include "c3d/grader/selftest.h"
#include "c3d/grader/value_match.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

TEST(Selftest, EveryBundledExercisePassesIncludingAPenAndPipPerformance) {
  for (const auto& d : test::bundled_exercises()) {
    SCOPED_TRACE(d.filename().string());
    test::TempDir dir;
    const auto prep = prepare_exercise(load_exercise((d / "exercise.json").string()));
    const auto r = run_selftest(prep, dir.file("st"));
    std::string lines;
    for (const auto& f : r.findings) lines += f + "\n";
    EXPECT_TRUE(r.passed) << lines;
    EXPECT_TRUE(r.has_performed) << lines;
    EXPECT_GT(r.performed.records, r.performed.commands);  // samples besides the commands
  }
}

TEST(PlaceByEye, EveryKindOfTheReferencesIsReproducedFromFreePoints) {
  const char* scene = R"(
    {"op": "point", "id": "A", "at": [0, 0, 0]}
    {"op": "point", "id": "B", "at": [0, 0, 1]}
    {"op": "line", "id": "ax", "through": ["A", "B"]}
    {"op": "point", "id": "Q", "at": [1, 0, 0]}
    {"op": "helix", "id": "h", "axis": "ax", "point": "Q", "parameter": 0.08, "angle": 720}
    {"op": "point_on", "id": "P", "object": "h", "near": [0, 1, 0.1257]}
    {"op": "frenet_frame", "id": "F", "curve": "h", "point": "P"}
    {"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"}
    {"op": "curvature_plane", "id": "S", "curve": "h", "point": "P"}
    {"op": "tangent", "id": "t", "curve": "h", "point": "P"}
    {"op": "osculating_sphere", "id": "Os", "curve": "h", "point": "P"}
    {"op": "curvature_radius", "id": "rho", "curve": "h", "point": "P"}
    {"op": "point", "id": "C", "at": [2, 0, 0]}
    {"op": "point", "id": "D", "at": [2, 1, 0]}
    {"op": "point", "id": "E", "at": [2.5, 0, 0]}
    {"op": "ellipse", "id": "e", "center": "C", "major": "D", "minor": "E"})";
  Construction c;
  std::istringstream in(scene);
  read_scene(in, [&](std::size_t, const nlohmann::json& cmd) { c.apply(cmd); });
  for (const char* id : {"F", "k", "S", "t", "Os", "rho", "e", "h"}) {
    SCOPED_TRACE(id);
    const Value ref = *c.find(id)->evaluation.value;
    Construction placed;
    std::vector<std::string> ops;
    for (const auto& cmd : commands_placing(ref, "x")) {
      placed.apply(cmd);
      ops.push_back(cmd["op"].get<std::string>());
    }
    auto o = placed.find("x");
    ASSERT_TRUE(o && o->evaluation.defined());
    const auto m = match_values(*o->evaluation.value, ref, {1e-6, 1e-4});
    EXPECT_TRUE(m.matches) << m.worst_field << " " << m.error;
  }
  EXPECT_THROW(commands_placing(ScalarValue{-1}, "x"), Error);
}

TEST(PlaceByEye, PrincipalCurvaturesOnABiquadraticPatchMatch) {
  const CurvaturesValue ref{{0.3, -0.2, 0.1}, 1.5, -0.5, Vec3(1, 1, 0).normalized(), Vec3(-1, 1, 0).normalized(),
                            {0, 0, 1}, -0.75, 0.5, "hyperbolic"};
  Construction placed;
  for (const auto& cmd : commands_placing(ref, "x")) placed.apply(cmd);
  const auto m = match_values(*placed.find("x")->evaluation.value, ref, {1e-6, 1e-6});
  EXPECT_TRUE(m.matches) << m.worst_field << " " << m.error;
}

}  // namespace
}  // namespace c3d::grader

namespace c3d::grader {
namespace {

TEST(SamplesOnly, ASessionOfTrackerSamplesIsGradedThroughTheInteractionLayer) {
  test::TempDir dir;
  const auto prep = prepare_exercise(load_exercise((test::exercises_dir() / "curvature" / "exercise.json").string()));
  const auto st = run_selftest(prep, dir.file("st"));
  ASSERT_TRUE(st.has_performed);
  // The pen-and-PIP session without its command records: samples and events only.
  const auto reader = journal::open_journal_reader(dir.file("st/performed.sqlite"));
  std::ofstream out(dir.file("samples.jsonl"));
  out << journal::session_header_line(reader->header()) << "\n";
  std::size_t samples = 0;
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    if (std::holds_alternative<journal::CommandRecord>(r)) return true;
    samples += std::holds_alternative<journal::Sample>(r);
    out << journal::session_record_line(r) << "\n";
    return true;
  });
  out.close();
  ASSERT_GT(samples, 1000u);
  const auto r = grade_session(prep, dir.file("samples.jsonl"));
  ASSERT_TRUE(r.graded) << r.error;
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("tracker samples only"), std::string::npos);
  EXPECT_EQ(r.commands, st.performed.commands);
  for (const auto& t : r.tasks) EXPECT_EQ(t.status, TaskStatus::Correct) << t.name << ": " << t.note;
}

}  // namespace
}  // namespace c3d::grader
