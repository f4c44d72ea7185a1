// Determinism: a session's samples fed twice (two layers, two constructions)
// give identical commands, events and state hashes - in this process and in
// another one (another address-space layout).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

void scene(Construction& c) {
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0.3,0.2,0]})");
  exec(c, R"({"op":"point","id":"C","at":[0.6,0,0.2]})");
  exec(c, R"({"op":"point","id":"D","at":[0.9,0.3,0.1]})");
  exec(c, R"({"op":"interpolate","id":"k","through":["A","B","C","D"]})");
  exec(c, R"({"op":"point","id":"Z0","at":[1.5,0,0]})");
  exec(c, R"({"op":"point","id":"Z1","at":[1.5,0,0.5]})");
  exec(c, R"({"op":"line","id":"ax","through":["Z0","Z1"]})");
}

/// A two-user session recorded against a live layer: returns its samples and
/// what the layer output while recording.
struct Recording {
  std::vector<journal::Sample> samples;
  LayerOutput output;
  std::string final_hash;
};

Recording record() {
  Construction c;
  scene(c);
  InteractionLayer layer(c);
  Rig u0(layer, 0, Vec3(0, 0, -2)), u1(layer, 1, Vec3(2, 0, -2));
  std::vector<journal::Sample> all;
  LayerOutput out;
  auto take = [&](Rig& r) {
    all.insert(all.end(), r.samples.begin(), r.samples.end());
    out.append(std::move(r.log));
    r.samples.clear();
    r.log = {};
  };
  auto sync = [](Rig& from, Rig& to) { to.t = from.t; };
  u0.start();
  take(u0);
  sync(u0, u1);
  u1.start();
  take(u1);
  sync(u1, u0);
  // User 0: three points, one glued to the curve.
  u0.press("sys:point");
  u0.click(Vec3(0.1, 0.5, 0.1));
  u0.click(Vec3(0.4, 0.6, 0.2));
  u0.press("sys:point");
  u0.select("k");
  u0.press("sys:point");
  u0.click(Vec3(0.45, 0.1, 0.11));
  u0.press("sys:point");
  take(u0);
  // User 1: a circle through three points, hovering first.
  sync(u0, u1);
  for (const char* id : {"A", "B", "C"}) u1.select(id);
  u1.hover("tab:2D");
  u1.press("tab:2D");
  u1.hover("op:circle");
  u1.hover("op:ellipse");
  u1.press("op:circle");
  u1.press("menu_right");
  u1.press("menu_right");
  take(u1);
  // User 0: drags A (the circle and the curve follow), previews and builds a
  // curvature circle, undoes and redoes it.
  sync(u1, u0);
  u0.drag("A", Vec3(0.05, -0.1, 0.02), 15);
  const std::string glued = layer.construction().objects().back().definition.id;
  u0.select(glued);
  u0.open(Menu::Diffgeo);
  u0.hover("op:curvature_circle");
  u0.hover("op:meusnier_point");
  u0.press("op:curvature_circle");
  u0.press("sys:undo");
  u0.press("sys:redo");
  take(u0);
  // User 1: a helix from the axis and a point, its angle slider, gaze.
  sync(u0, u1);
  u1.select("ax");
  u1.select("D");
  u1.open(Menu::Transform);
  u1.press("op:helix");
  const std::string helix = layer.construction().objects().back().definition.id;
  u1.select(helix);
  const Vec3 s0 = *u1.widget_tip("slider:angle", 0.1), s1 = *u1.widget_tip("slider:angle", 0.6);
  u1.move_to(s0);
  u1.pen(s0, true);
  for (int i = 1; i <= 8; ++i) u1.pen(s0 + (s1 - s0) * (i / 8.0), true);
  u1.pen(s1, false);
  for (int i = 0; i < 30; ++i) {
    journal::Sample h;
    h.t = (u1.t += Rig::kDt);
    h.device = "hmd1";
    h.pos = Vec3(2, -1, 1.6 + 0.001 * i);
    h.rot = {std::cos(0.01 * i), std::sin(0.01 * i), 0, 0};
    u1.send(h);
  }
  take(u1);
  return {all, std::move(out), state_hash(c)};
}

LayerOutput replay(const std::vector<journal::Sample>& samples, std::string& hash) {
  Construction c;
  scene(c);
  InteractionLayer layer(c);
  LayerOutput out;
  for (const auto& s : samples) out.append(layer.feed(s));
  hash = state_hash(c);
  return out;
}

std::string digest(const Recording& r) { return sha256_hex(dump(r.output) + r.final_hash); }

TEST(InteractionDeterminism, ReplayingTheSamplesGivesTheSameCommandsEventsAndHashes) {
  const Recording rec = record();
  ASSERT_GT(rec.output.commands.size(), 10u);
  ASSERT_FALSE(events_of(rec.output, "preview").empty());
  ASSERT_FALSE(events_of(rec.output, "gaze").empty());
  std::string h1, h2;
  const LayerOutput a = replay(rec.samples, h1);
  const LayerOutput b = replay(rec.samples, h2);
  EXPECT_EQ(dump(a), dump(rec.output));
  EXPECT_EQ(dump(b), dump(a));
  EXPECT_EQ(h1, rec.final_hash);
  EXPECT_EQ(h2, rec.final_hash);
  // Every command's hash is the state after it: replaying the commands alone agrees.
  Construction c;
  scene(c);
  for (const auto& cmd : a.commands) {
    c.apply(json::parse(cmd.command.dump()));
    ASSERT_TRUE(cmd.hash);
    EXPECT_EQ(state_hash(c), *cmd.hash) << cmd.command.dump();
  }
  // The sequence numbers count up from 1.
  for (std::size_t i = 0; i < a.commands.size(); ++i) EXPECT_EQ(a.commands[i].seq, int64_t(i + 1));
}

// Run by the next test in a child process.
TEST(InteractionDeterminism, DigestForAnotherProcess) {
  const char* out = std::getenv("C3D_INTERACTION_DIGEST_FILE");
  if (!out) GTEST_SKIP() << "run by InteractionDeterminism.SameInAnotherProcess";
  std::ofstream(out) << digest(record());
}

TEST(InteractionDeterminism, SameInAnotherProcess) {
  if (std::getenv("C3D_INTERACTION_DIGEST_FILE")) GTEST_SKIP();
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  ASSERT_GT(n, 0);
  exe[n] = 0;
  const auto file = std::filesystem::temp_directory_path() /
                    ("c3d_interaction_digest_" + std::to_string(getpid()));
  const std::string cmd = "C3D_INTERACTION_DIGEST_FILE='" + file.string() + "' '" +
                          std::string(exe) +
                          "' --gtest_filter=InteractionDeterminism.DigestForAnotherProcess "
                          ">/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(file);
  std::string theirs;
  in >> theirs;
  std::filesystem::remove(file);
  EXPECT_EQ(theirs.size(), 64u);
  EXPECT_EQ(theirs, digest(record()));
}

}  // namespace
