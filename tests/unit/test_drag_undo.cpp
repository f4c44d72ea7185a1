// Moves that carry the same "drag" token on the same object are one undo step:
// undo takes the whole drag back, and the history does not grow during it.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/errors.h"
#include "c3d/core/state_hash.h"

namespace {

using nlohmann::json;

void setup(c3d::Construction& c) {
  c.apply(json::parse(R"({"op":"point","id":"A","at":[0,0,0]})"));
  c.apply(json::parse(R"({"op":"point","id":"B","at":[1,0,0]})"));
  c.apply(json::parse(R"({"op":"midpoint","id":"M","of":["A","B"]})"));
}

json move(double x, const char* drag) {
  json m = {{"op", "move"}, {"id", "A"}, {"to", {x, 1.0, 0.0}}};
  if (drag) m["drag"] = drag;
  return m;
}

}  // namespace

TEST(DragUndo, OneUndoTakesTheWholeDragBack) {
  c3d::Construction c;
  setup(c);
  const std::string before = c3d::state_hash(c);
  const std::size_t position = c.undo_position();
  for (int i = 1; i <= 20; ++i) c.apply(move(0.1 * i, "pen0:1"));
  EXPECT_EQ(c.undo_position(), position + 1);
  const std::string after = c3d::state_hash(c);
  c.apply(json::parse(R"({"op":"undo"})"));
  EXPECT_EQ(c3d::state_hash(c), before);
  c.apply(json::parse(R"({"op":"redo"})"));
  EXPECT_EQ(c3d::state_hash(c), after);
  EXPECT_DOUBLE_EQ(c.find("M")->evaluation.value ? std::get<c3d::PointValue>(*c.find("M")->evaluation.value).point.x() : -1, 1.5);
}

TEST(DragUndo, MovesWithoutATokenOrWithAnotherTokenAreSeparateSteps) {
  c3d::Construction c;
  setup(c);
  const std::size_t position = c.undo_position();
  c.apply(move(0.1, nullptr));
  c.apply(move(0.2, nullptr));
  c.apply(move(0.3, "pen0:1"));
  c.apply(move(0.4, "pen0:2"));
  EXPECT_EQ(c.undo_position(), position + 4);
}

TEST(DragUndo, AnotherCommandEndsTheDrag) {
  c3d::Construction c;
  setup(c);
  const std::size_t position = c.undo_position();
  c.apply(move(0.1, "d"));
  c.apply(json::parse(R"({"op":"point","id":"C","at":[5,5,5]})"));
  c.apply(move(0.2, "d"));
  EXPECT_EQ(c.undo_position(), position + 3);
}

TEST(DragUndo, InvalidTokenIsRejected) {
  c3d::Construction c;
  setup(c);
  const std::string before = c3d::state_hash(c);
  json m = move(0.1, nullptr);
  m["drag"] = 7;
  EXPECT_THROW(c.apply(m), c3d::CommandError);
  EXPECT_EQ(c3d::state_hash(c), before);
}
