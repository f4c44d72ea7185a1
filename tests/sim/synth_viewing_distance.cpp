// SynthOptions::viewing_distance: the student stands closer to (or farther
// from) the scene; the whole body (eyes, pen hand, PIP) moves with the eyes,
// the construction is the same, only a changed distance is recorded, and
// `c3d-sim synth --viewing-distance` writes a session that replays.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <variant>

#include "synth_support.h"

namespace c3d::synth_test {
namespace {

const char* kTwoPoints = R"({"op": "point", "id": "A", "at": [-0.06, 0.02, 0.08]}
{"op": "point", "id": "B", "at": [0.06, 0.0, 0.1]}
)";

struct Performed {
  MemoryJournal journal;
  SynthResult result;
  std::vector<journal::Sample> of(const std::string& device) const {
    std::vector<journal::Sample> out;
    for (const auto& r : journal.records)
      if (const auto* s = std::get_if<journal::Sample>(&r); s && s->device == device) out.push_back(*s);
    return out;
  }
};

std::unique_ptr<Performed> perform(double distance) {
  auto p = std::make_unique<Performed>();
  SynthOptions o;
  o.rate = 60;
  o.viewing_distance = distance;
  p->result = synthesize(script_of(kTwoPoints), o, p->journal);
  return p;
}

/// Distances from the eyes to the pen's tip while it clicks the script's
/// points (not the PIP's buttons).
std::vector<double> eye_to_tip_at_clicks(const Performed& p) {
  const auto hmd = p.of("hmd0"), pen = p.of("pen0");
  const Vec3 points[] = {{-0.06, 0.02, 0.08}, {0.06, 0.0, 0.1}};
  std::vector<double> d;
  for (std::size_t i = 0; i < std::min(hmd.size(), pen.size()); ++i)
    for (const Vec3& q : points)
      if ((pen[i].buttons & 1) && (pen[i].pos - q).norm() < 1e-6) d.push_back((hmd[i].pos - pen[i].pos).norm());
  return d;
}

TEST(SynthViewingDistance, TheBodyMovesWithTheEyesAndTheConstructionStays) {
  const auto near = perform(0.3), usual = perform(0.75);
  EXPECT_TRUE(near->result.exact);
  EXPECT_EQ(near->result.final_hash, usual->result.final_hash);
  // At the start nothing has moved yet: eyes, PIP and pen are the default's,
  // 0.45 m closer to the scene (+y).
  for (const char* device : {"hmd0", "pip0", "pen0"}) {
    const auto a = near->of(device).front(), b = usual->of(device).front();
    EXPECT_LT((a.pos - b.pos - Vec3(0, 0.45, 0)).norm(), 1e-12) << device;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a.rot[k], b.rot[k], 1e-12) << device;
  }
  // The scene's front (y = 0 here) is `distance` ahead of the eyes, less the 4 cm lean.
  EXPECT_NEAR(usual->of("hmd0").front().pos.y(), -0.75, 0.04 + 1e-9);
  EXPECT_NEAR(near->of("hmd0").front().pos.y(), -0.3, 0.04 + 1e-9);
  // What the head looks at (the clicked points) is about half a metre away
  // instead of 0.8 m.
  const auto dn = eye_to_tip_at_clicks(*near), du = eye_to_tip_at_clicks(*usual);
  ASSERT_FALSE(dn.empty());
  ASSERT_FALSE(du.empty());
  std::printf("eyes to the clicked points: %.3f-%.3f m at 0.75, %.3f-%.3f m at 0.3\n",
              *std::min_element(du.begin(), du.end()), *std::max_element(du.begin(), du.end()),
              *std::min_element(dn.begin(), dn.end()), *std::max_element(dn.begin(), dn.end()));
  EXPECT_GT(*std::min_element(du.begin(), du.end()), 0.75);
  EXPECT_GT(*std::min_element(dn.begin(), dn.end()), 0.4);
  EXPECT_LT(*std::max_element(dn.begin(), dn.end()), 0.6);
}

TEST(SynthViewingDistance, OnlyAChangedDistanceIsInTheHeaderAndABadOneIsRefused) {
  const auto near = perform(0.3), usual = perform(0.75);
  EXPECT_EQ(near->journal.header.fields.value("viewing_distance", 0.0), 0.3);
  EXPECT_FALSE(usual->journal.header.fields.contains("viewing_distance"));
  for (double bad : {0.1, 2.5, std::nan("")}) {
    SynthOptions o;
    o.viewing_distance = bad;
    MemoryJournal j;
    try {
      synthesize(script_of(kTwoPoints), o, j);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ScriptError& e) {
      EXPECT_NE(std::string(e.what()).find("viewing distance"), std::string::npos) << e.what();
    }
  }
}

TEST(SynthViewingDistance, CommandLineOptionWritesASessionThatReplays) {
  ASSERT_TRUE(std::filesystem::exists(sim_binary())) << "build c3d-sim first: " << sim_binary();
  const std::string script = temp_path("viewing.jsonl"), out = temp_path("viewing.sqlite");
  std::ofstream(script) << kTwoPoints;
  std::filesystem::remove(out);
  std::string log;
  ASSERT_EQ(run(sim_binary() + " synth " + script + " -o " + out + " --rate 60 --viewing-distance 0.3", &log), 0) << log;
  EXPECT_EQ(run(std::string(C3D_BINARY) + " replay --verify " + out, &log), 0) << log;
  // Outside 0.2-2 m: a usage error, no file.
  const std::string bad = temp_path("viewing_bad.sqlite");
  std::filesystem::remove(bad);
  EXPECT_EQ(run(sim_binary() + " synth " + script + " -o " + bad + " --viewing-distance 0.1", &log), 2) << log;
  EXPECT_FALSE(std::filesystem::exists(bad));
  std::filesystem::remove(out);
  std::filesystem::remove(script);
}

}  // namespace
}  // namespace c3d::synth_test
