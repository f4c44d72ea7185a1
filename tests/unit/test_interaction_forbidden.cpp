// An exercise's forbidden operations are not on the PIP (the panel offers
// only the others, Cinderella's chosen tools): the remaining buttons close
// up, a press where a forbidden button would be does not perform it, point
// mode and the like refuse a forbidden command on the status line, and the
// session header's "forbid" lets a replay of the samples lay out the same
// panel and derive the same commands (without it, the full panel).
#include <gtest/gtest.h>

#include "c3d/core/interaction/sample_replay.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/session_jsonl.h"
#include "interaction_test_support.h"
#include "test_helpers.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

interaction::InteractionOptions forbidding(std::vector<std::string> names) {
  interaction::InteractionOptions o;
  o.forbidden = std::move(names);
  return o;
}

const Widget* find_widget(const std::vector<Widget>& ws, const std::string& name) {
  for (const Widget& w : ws)
    if (w.name == name) return &w;
  return nullptr;
}

std::vector<std::string> ops_of(const LayerOutput& o) {
  std::vector<std::string> out;
  for (const auto& r : o.commands) out.push_back(r.command.value("op", std::string()));
  return out;
}

/// Two points made in point mode, both selected, the Construct menu open, and
/// a press at the centre of where the full panel has midpoint's button.
struct PressWhereMidpointWas {
  Construction c;
  InteractionLayer layer;
  Rig rig;
  explicit PressWhereMidpointWas(const interaction::InteractionOptions& o) : layer(c, o), rig(layer) {
    rig.start();
    rig.press("sys:point");
    rig.click(Vec3(0, 0, 0));
    rig.click(Vec3(0.2, 0, 0));
    rig.press("sys:point");
    rig.select("obj1");
    rig.select("obj2");
    rig.open(Menu::Construct);
    // The full panel's midpoint button, Construct open at the same scroll offset.
    Construction scratch;
    InteractionLayer full(scratch);
    const auto ws = full.layout().widgets(layer.view(0).menu_offset, Menu::Construct);
    const Widget* mid = find_widget(ws, "op:midpoint");
    if (!mid) throw std::runtime_error("the full panel has no midpoint button");
    const Vec2 centre = mid->rect.center();
    const Vec3 tip = *layer.panel_to_world(0, Vec3(centre.x(), centre.y(), 0.005));
    rig.move_to(tip);
    rig.pen(tip, true);
    rig.pen(tip, false);
    rig.rest();
  }
};

TEST(ForbiddenOperations, AreNotOnThePanelAndTheOthersCloseUp) {
  Construction c;
  const PipLayout full;
  PipLayout forbidding_midpoint;
  forbidding_midpoint.set_forbidden({"midpoint", "torsion"});
  EXPECT_TRUE(forbidding_midpoint.is_forbidden("midpoint"));
  EXPECT_FALSE(forbidding_midpoint.is_forbidden("symmetry_plane"));
  const auto& all = full.buttons(Menu::Construct);
  const auto& offered = forbidding_midpoint.buttons(Menu::Construct);
  ASSERT_EQ(offered.size() + 1, all.size());
  EXPECT_EQ(all[0].name, "op:midpoint");
  for (std::size_t i = 0; i < offered.size(); ++i) EXPECT_EQ(offered[i].name, all[i + 1].name);
  EXPECT_EQ(forbidding_midpoint.buttons(Menu::Diffgeo).size() + 1, full.buttons(Menu::Diffgeo).size());
  EXPECT_EQ(forbidding_midpoint.bar(), full.bar());  // the menus stay
  // The widgets: symmetry plane takes midpoint's place.
  const auto ws = forbidding_midpoint.widgets(0, Menu::Construct);
  const auto ws_full = full.widgets(0, Menu::Construct);
  EXPECT_FALSE(find_widget(ws, "op:midpoint"));
  ASSERT_TRUE(find_widget(ws, "op:symmetry_plane"));
  const Rect a = find_widget(ws, "op:symmetry_plane")->rect, b = find_widget(ws_full, "op:midpoint")->rect;
  EXPECT_EQ(a.x0, b.x0);
  EXPECT_EQ(a.y0, b.y0);
}

TEST(ForbiddenOperations, APressWhereTheButtonWouldBeDoesNotPerformIt) {
  PressWhereMidpointWas s(forbidding({"midpoint"}));
  EXPECT_EQ(ops_of(s.rig.log), (std::vector<std::string>{"point", "point", "symmetry_plane"}))
      << dump(s.rig.log);
  EXPECT_FALSE(s.c.find("obj3") && s.c.find("obj3")->definition.op->name == "midpoint");
  // The same presses on the full panel make the midpoint.
  PressWhereMidpointWas full({});
  EXPECT_EQ(ops_of(full.rig.log), (std::vector<std::string>{"point", "point", "midpoint"}));
}

TEST(ForbiddenOperations, PointModeRefusesAForbiddenPoint) {
  Construction c;
  InteractionLayer layer(c, forbidding({"point"}));
  Rig rig(layer);
  rig.start();
  rig.press("sys:point");
  rig.click(Vec3(0, 0, 0));
  EXPECT_TRUE(rig.log.commands.empty());
  EXPECT_EQ(last_status(rig.last), "'point' is not offered in this exercise");
  EXPECT_FALSE(c.find("obj1"));
}

std::string session_of(const interaction::InteractionOptions* recorded, const std::vector<journal::Sample>& samples) {
  journal::SessionHeader h;
  h.fields["users"] = {0};
  h.fields["devices"] = {"hmd0", "pip0", "pen0"};
  if (recorded) h.fields["interaction"] = {{"forbid", recorded->forbidden}};
  std::string out = journal::session_header_line(h) + "\n";
  for (const auto& s : samples) out += journal::session_record_line(journal::Record(s)) + "\n";
  return out;
}

TEST(ForbiddenOperations, TheHeaderListLetsASamplesOnlyReplayDeriveTheSameCommands) {
  const auto options = forbidding({"midpoint"});
  PressWhereMidpointWas s(options);
  test::TempDir dir;
  auto derive = [&](const std::string& path, std::vector<std::string>* forbidden_read) {
    auto reader = journal::open_journal_reader(path);
    interaction::SampleReplayOptions o;
    o.interaction = interaction::recorded_interaction_options(reader->header());
    if (forbidden_read) *forbidden_read = o.interaction.forbidden;
    Construction c;
    std::vector<journal::CommandRecord> derived;
    interaction::SampleReplaySinks sinks;
    sinks.command = [&](const interaction::DerivedCommand& d) { derived.push_back(d.record); };
    interaction::replay_samples(*reader, c, o, sinks);
    std::string text;
    for (const auto& r : derived) text += r.command.dump() + "\n";
    return text;
  };
  std::string recorded;
  for (const auto& r : s.rig.log.commands) recorded += r.command.dump() + "\n";
  std::vector<std::string> read;
  EXPECT_EQ(derive(dir.write("forbid.jsonl", session_of(&options, s.rig.samples)), &read), recorded);
  EXPECT_EQ(read, options.forbidden);
  // A header without the list (an older session) lays out the full panel: the press makes the midpoint.
  const std::string old = derive(dir.write("old.jsonl", session_of(nullptr, s.rig.samples)), nullptr);
  EXPECT_NE(old, recorded);
  EXPECT_NE(old.find("\"midpoint\""), std::string::npos) << old;
}

TEST(ForbiddenOperations, AMalformedHeaderListIsAnErrorNamingIt) {
  journal::SessionHeader h;
  h.fields["interaction"] = {{"forbid", "midpoint"}};
  try {
    interaction::recorded_interaction_options(h);
    FAIL() << "a forbid that is no list was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'forbid'"), std::string::npos) << e.what();
  }
  h.fields["interaction"] = {{"forbid", {"midpoint", 3}}};
  EXPECT_THROW(interaction::recorded_interaction_options(h), Error);
}

}  // namespace
