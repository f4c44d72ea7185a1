// The fields of each value kind are listed once (value_fields.h): `c3d eval`
// prints exactly the table's printed fields, for every kind; the grader's
// direction fields are the table's unit vectors; snapshots restore every kind.
#include <gtest/gtest.h>

#include <set>

#include "c3d/core/construction_snapshot.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "c3d/core/value_fields.h"
#include "test_helpers.h"

namespace c3d::test {
namespace {

/// One object of every kind (and a line with and without its two points).
const char* const kEveryKind = R"({"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [1, 0, 0]}
{"op": "point", "id": "C", "at": [0, 1, 0]}
{"op": "point", "id": "D", "at": [0, 0, 1]}
{"op": "line", "id": "ab", "through": ["A", "B"]}
{"op": "plane", "id": "abc", "through": ["A", "B", "C"]}
{"op": "line_normal_to_plane", "id": "n", "plane": "abc", "point": "D"}
{"op": "circle", "id": "k", "through": ["A", "B", "C"]}
{"op": "ellipse", "id": "e", "center": "A", "major": "B", "minor": "C"}
{"op": "sphere", "id": "s", "center": "A", "radius": 0.5}
{"op": "line", "id": "axis", "through": ["A", "D"]}
{"op": "helix", "id": "h", "axis": "axis", "point": "B", "parameter": 0.1}
{"op": "point_on", "id": "P", "object": "h", "t": 0.5}
{"op": "frenet_frame", "id": "f", "curve": "h", "point": "P"}
{"op": "point_on", "id": "Q", "object": "s", "near": [0, 0, 1]}
{"op": "principal_curvatures", "id": "pc", "surface": "s", "point": "Q"}
{"op": "distance", "id": "d", "of": ["A", "B"]}
{"op": "revolve", "id": "r", "profile": "k", "axis": "axis"}
{"op": "point", "id": "E", "at": [1, 1, 1]}
{"op": "cuboid", "id": "box", "corner": "A", "opposite": "E"}
)";

TEST(ValueFields, EvalPrintsExactlyTheTablesFieldsForEveryKind) {
  Scene s(kEveryKind);
  std::set<Kind> seen;
  for (const ObjectView& o : s.c.objects()) {
    ASSERT_TRUE(o.evaluation.defined()) << o.definition.id << ": " << o.evaluation.reason;
    const auto j = object_to_json(s.c, o);
    std::vector<std::string> printed;
    for (const auto& [key, value] : j.items())
      if (key != "id" && key != "op" && key != "kind" && key != "defined" && key != "bbox" && key != "from" &&
          key != "to")
        printed.push_back(key);
    EXPECT_EQ(printed, printed_field_names(o.evaluation.kind)) << j.dump();
    // A line through two points also prints them.
    const bool two_points = o.definition.id == "ab" || o.definition.id == "axis";
    EXPECT_EQ(j.contains("from") && j.contains("to"), two_points) << j.dump();
    seen.insert(o.evaluation.kind);
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kKindCount));
}

TEST(ValueFields, DirectionsAreTheTablesUnitVectors) {
  EXPECT_TRUE(is_direction_field(Kind::Line, "direction"));
  EXPECT_FALSE(is_direction_field(Kind::Line, "point"));
  EXPECT_TRUE(is_direction_field(Kind::Ellipse, "major_direction"));
  EXPECT_TRUE(is_direction_field(Kind::Curvatures, "dir2"));
  EXPECT_FALSE(is_direction_field(Kind::Curvatures, "k1"));
  EXPECT_FALSE(is_direction_field(Kind::Circle, "x_axis"));  // not printed, so not comparable
  EXPECT_FALSE(is_direction_field(Kind::Curve, "start"));
  // Every printed unit vector of the output has length 1.
  Scene s(kEveryKind);
  for (const ObjectView& o : s.c.objects()) {
    const auto j = object_to_json(s.c, o);
    for (const std::string& name : printed_field_names(o.evaluation.kind))
      if (is_direction_field(o.evaluation.kind, name))
        EXPECT_NEAR(to_vec(j[name]).norm(), 1.0, 1e-12) << o.definition.id << "." << name;
  }
}

TEST(ValueFields, ASnapshotRestoresEveryKindToTheSameHash) {
  Scene s(kEveryKind);
  const std::string bytes = ConstructionSnapshot::capture(s.c);
  Construction restored;
  ConstructionSnapshot::restore(restored, bytes);
  EXPECT_EQ(state_hash(restored), state_hash(s.c));
  EXPECT_EQ(construction_to_text(restored), construction_to_text(s.c));
}

}  // namespace
}  // namespace c3d::test
