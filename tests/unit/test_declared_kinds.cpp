// What an operation declares it produces: every object of every bundled and
// reference scene has its operation's declared kind or one of its declared
// results, and an object that is undefined while referenced (a projection,
// an intersection: their inputs decide the kind) is taken as any kind its
// operation can produce, its evaluation deciding.
#include <gtest/gtest.h>

#include <filesystem>

#include "c3d/core/errors.h"
#include "test_helpers.h"

namespace c3d::test {
namespace {

namespace fs = std::filesystem;

TEST(DeclaredKinds, EveryObjectOfTheBundledScenesHasADeclaredKind) {
  int checked = 0;
  for (const fs::path dir : {fs::path(C3D_SOURCE_DIR) / "recordings/scenes", fs::path(C3D_REFERENCE_DIR)})
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".jsonl") continue;
      Scene s(read_file(e.path()));
      for (const ObjectView& o : s.c.objects()) {
        if (!o.evaluation.defined()) continue;
        const OperationSpec& op = *o.definition.op;
        const Kind k = o.evaluation.kind;
        EXPECT_TRUE(k == op.result || op.results.contains(k))
            << e.path().filename() << ": '" << o.definition.id << "' (" << op.name << ") is a " << kind_name(k);
        ++checked;
      }
    }
  EXPECT_GT(checked, 100);
}

// While A = B the line AB, its intersection with a plane and the
// projection of that are undefined, yet a midpoint may take the projection.
const char* const kUndefinedProjection = R"(
{"op": "point", "id": "A", "at": [1, 2, 3]}
{"op": "point", "id": "B", "at": [1, 2, 3]}
{"op": "point", "id": "C", "at": [0, 0, 0]}
{"op": "point", "id": "D", "at": [0, 0, 1]}
{"op": "line", "id": "l", "through": ["A", "B"]}
{"op": "line", "id": "m", "through": ["C", "D"]}
{"op": "point", "id": "E", "at": [0, 1, 2]}
{"op": "point", "id": "F", "at": [1, 0, 2]}
{"op": "plane", "id": "p", "through": ["C", "E", "F"]}
{"op": "intersect", "id": "X", "of": ["l", "p"]}
{"op": "project", "id": "Xp", "object": "X", "onto": "xy"}
{"op": "midpoint", "id": "M", "of": ["Xp", "C"]}
)";

TEST(DeclaredKinds, AnUndefinedProjectionIsTakenAsAPointAndItsEvaluationDecides) {
  Scene s(kUndefinedProjection);
  EXPECT_FALSE(s.defined("Xp"));
  EXPECT_EQ(s.json("Xp")["kind"], "curve");  // what an undefined projection reports
  EXPECT_FALSE(s.defined("M"));
  // A moves off B: the line meets the plane at a point, projected onto z = 0.
  s.apply(R"({"op": "move", "id": "A", "to": [1, 2, 5]})");
  ASSERT_TRUE(s.defined("M")) << s.reason("M") << s.reason("X");
  // l is x = 1, y = 2; the plane through C (0, 0, 0), E (0, 1, 2) and
  // F (1, 0, 2) has the normal E x F = (2, 2, -1): z = 2x + 2y = 6 there.
  EXPECT_LT((s.point("X") - Vec3(1, 2, 6)).norm(), 1e-12);
  EXPECT_LT((s.point("M") - Vec3(0.5, 1, 0)).norm(), 1e-12);
}

TEST(DeclaredKinds, ADependentGivenAnotherKindThanItTakesIsUndefinedWithTheReason) {
  // The projection of a line along z onto xy is a point; of a slanted line, a line.
  Scene s(R"({"op": "point", "id": "A", "at": [1, 2, 3]}
{"op": "point", "id": "B", "at": [1, 2, 3]}
{"op": "point", "id": "C", "at": [0, 0, 0]}
{"op": "line", "id": "l", "through": ["A", "B"]}
{"op": "project", "id": "lp", "object": "l", "onto": "xy"}
{"op": "midpoint", "id": "M", "of": ["lp", "C"]})");
  EXPECT_FALSE(s.defined("M"));
  s.apply(R"({"op": "move", "id": "B", "to": [1, 2, 4]})");
  ASSERT_TRUE(s.defined("M")) << s.reason("M");
  EXPECT_LT((s.point("M") - Vec3(0.5, 1, 0)).norm(), 1e-15);
  s.apply(R"({"op": "move", "id": "B", "to": [2, 2, 4]})");
  EXPECT_EQ(s.json("lp")["kind"], "line");
  EXPECT_FALSE(s.defined("M"));
  EXPECT_EQ(s.reason("M"), "its input 'lp' is a line, and 'of' takes a point") << s.reason("M");
  // The construction goes on: back to a vertical line, the midpoint is back.
  s.apply(R"({"op": "move", "id": "B", "to": [1, 2, 4]})");
  EXPECT_TRUE(s.defined("M"));
}

TEST(DeclaredKinds, AnOperationWithOneResultIsStillCheckedAtTheCommand) {
  Scene s(R"({"op": "point", "id": "A", "at": [1, 2, 3]}
{"op": "point", "id": "B", "at": [1, 2, 3]}
{"op": "line", "id": "l", "through": ["A", "B"]})");
  EXPECT_FALSE(s.defined("l"));
  try {
    s.apply(R"({"op": "midpoint", "id": "M", "of": ["l", "A"]})");
    ADD_FAILURE() << "an undefined line was taken as a point";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'l' is a line, expected a point"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace c3d::test
