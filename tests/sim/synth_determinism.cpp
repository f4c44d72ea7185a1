// Determinism: the same script and options give byte-identical journals;
// another seed gives another session (with noise) but the same construction
// shape; synthesized sessions verify with `c3d replay --verify`.
#include "synth_support.h"

namespace {

using namespace c3d;
using namespace c3d::synth_test;

const char* const kScript = R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0.3,0.05,0.1]}
{"op":"point","id":"C","at":[0.25,0.3,0]}
{"op":"circle","id":"k","through":["A","B","C"]}
{"op":"point_on","id":"P","object":"k","near":[0.3,0.05,0.101]}
{"op":"tangent","id":"t","curve":"k","point":"P"}
{"op":"move","id":"B","to":[0.32,0.08,0.12]}
)";

TEST(SynthDeterminism, SameScriptAndSeedGiveIdenticalJournalBytes) {
  const Script s = script_of(kScript);
  for (bool noisy : {false, true}) {
    SynthOptions o;
    if (noisy) o.noise = {.position = 0.0005, .rotation = 0.2, .latency = 0.01, .drop = 0.02};
    const std::string a = temp_path("det_a.sqlite"), b = temp_path("det_b.sqlite");
    synthesize_to_file(s, o, a);
    synthesize_to_file(s, o, b);
    const std::string x = read_bytes(a), y = read_bytes(b);
    EXPECT_GT(x.size(), 10000u);
    EXPECT_TRUE(x == y) << "noise " << noisy;
  }
}

TEST(SynthDeterminism, AnotherSeedGivesAnotherNoisySession) {
  const Script s = script_of(kScript);
  SynthOptions o;
  o.noise.position = 0.0005;
  MemoryJournal a, b;
  synthesize(s, o, a);
  o.seed = 2;
  synthesize(s, o, b);
  EXPECT_NE(command_text(commands_of(a.records)), command_text(commands_of(b.records)));
}

TEST(SynthDeterminism, SessionsVerifyWithReplay) {
  const Script s = script_of(kScript);
  for (bool noisy : {false, true}) {
    SynthOptions o;
    if (noisy) o.noise = {.position = 0.0005, .rotation = 0.2, .latency = 0.01, .drop = 0.02};
    const std::string path = temp_path("verify.sqlite");
    synthesize_to_file(s, o, path);
    std::string out;
    EXPECT_EQ(run(std::string(C3D_BINARY) + " replay --verify " + path, &out), 0) << out;
    EXPECT_EQ(run(std::string(C3D_BINARY) + " journal verify " + path, &out), 0) << out;
  }
}

TEST(SynthDeterminism, SampleTimesFollowTheRateInWholeNanoseconds) {
  const Script s = script_of(kScript);
  SynthOptions o;
  o.rate = 90;
  MemoryJournal j;
  synthesize(s, o, j);
  EXPECT_EQ(j.header.fields["rate"], 90.0);
  std::vector<double> pen;
  for (const auto& r : j.records)
    if (const auto* x = std::get_if<journal::Sample>(&r); x && x->device == "pen0") pen.push_back(x->t);
  ASSERT_GT(pen.size(), 100u);
  for (std::size_t i = 1; i < pen.size(); ++i) {
    EXPECT_NEAR(pen[i] - pen[i - 1], 1.0 / 90, 2e-9);
    const double ns = std::round(pen[i] * 1e9);
    EXPECT_EQ(pen[i], ns / 1e9);
  }
}

}  // namespace
