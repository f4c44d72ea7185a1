// `c3d-sim synth`'s command line: a bad script names its line and exits 1,
// usage errors exit 2, a failed synthesis leaves no file behind.
#include <filesystem>

#include "synth_support.h"

namespace {

using namespace c3d::synth_test;
namespace fs = std::filesystem;

std::string write_script(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

struct CliRun {
  int code;
  std::string out;
};
CliRun synth(const std::string& args) {
  CliRun r;
  r.code = run(sim_binary() + " synth " + args, &r.out);
  return r;
}

class SynthCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(sim_binary())) << "build c3d-sim first: " << sim_binary();
  }
};

TEST_F(SynthCli, WritesASessionThatVerifies) {
  const auto script = write_script("ok.jsonl",
                                   "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\n"
                                   "{\"op\":\"point\",\"id\":\"B\",\"at\":[0.2,0.1,0]}\n"
                                   "{\"op\":\"line\",\"id\":\"l\",\"through\":[\"A\",\"B\"]}\n");
  const auto out = temp_path("ok.sqlite");
  const CliRun r = synth(script + " -o " + out + " --rate 60 --seed 3");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("exactly the script's construction"), std::string::npos) << r.out;
  std::string replay;
  EXPECT_EQ(run(std::string(C3D_BINARY) + " replay --verify " + out, &replay), 0) << replay;
  EXPECT_NE(replay.find("\"op\":\"line\""), std::string::npos);
}

TEST_F(SynthCli, JsonLinesOutputWithStudentAndExerciseImportsAndVerifies) {
  const auto script = write_script("jl.jsonl",
                                   "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\n"
                                   "{\"op\":\"point\",\"id\":\"B\",\"at\":[0.2,0.1,0]}\n"
                                   "{\"op\":\"line\",\"id\":\"l\",\"through\":[\"A\",\"B\"]}\n");
  const auto out = temp_path("session.jsonl");
  const CliRun r = synth(script + " -o " + out + " --student ada --exercise lines");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(out);
  std::string first;
  std::getline(in, first);
  const auto header = nlohmann::json::parse(first);
  EXPECT_EQ(header["format"], "c3d-session");
  EXPECT_EQ(header["student"], "ada");
  EXPECT_EQ(header["exercise"], "lines");
  EXPECT_EQ(header["generator"], "c3d-sim synth");
  const auto db = temp_path("imported.sqlite");
  std::string log;
  ASSERT_EQ(run(std::string(C3D_BINARY) + " journal import " + out + " " + db, &log), 0) << log;
  EXPECT_EQ(run(std::string(C3D_BINARY) + " replay --verify " + db, &log), 0) << log;
  EXPECT_EQ(run(std::string(C3D_BINARY) + " replay --verify " + out, &log), 0) << log;
  // Never overwritten.
  EXPECT_EQ(synth(script + " -o " + out).code, 1);
}

TEST_F(SynthCli, MalformedLineIsNamedAndExits1) {
  const auto script = write_script("bad.jsonl",
                                   "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\n"
                                   "# a comment\n"
                                   "{\"op\":\"point\",\"id\":\"B\",\"at\":[0,0,\n");
  const auto out = temp_path("bad.sqlite");
  const CliRun r = synth(script + " -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("bad.jsonl:3:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SynthCli, CommandTheKernelRejectsIsNamed) {
  const auto script = write_script("unknown.jsonl",
                                   "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\n"
                                   "{\"op\":\"line\",\"id\":\"l\",\"through\":[\"A\",\"Z\"]}\n");
  const CliRun r = synth(script + " -o " + temp_path("unknown.sqlite"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("unknown.jsonl:2:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Z"), std::string::npos) << r.out;
}

TEST_F(SynthCli, CommandsThePipCannotGiveAreNamedAndLeaveNoFile) {
  struct Case {
    const char* line;
    const char* says;
  };
  const Case cases[] = {
      {R"({"op":"sphere","id":"s","center":"A","radius":0.2})", "'radius' of sphere"},
      // Three control points: the PIP gives degree 2 (3 lowered to n - 1), so only another is refused.
      {R"({"op":"bspline","id":"b","control":["A","B","C"],"degree":1})", "'degree' of bspline"},
      {R"({"op":"point","id":"Q","at":[0.1,0,0],"color":"#00ff00"})", "colour"},
      {R"({"op":"helix","id":"h","axis":"l","point":"C","parameter":0.0125})", "parameter slider"},
  };
  for (const Case& c : cases) {
    const auto script = write_script(
        "pip.jsonl", std::string("{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\n"
                                 "{\"op\":\"point\",\"id\":\"B\",\"at\":[0.2,0,0]}\n"
                                 "{\"op\":\"point\",\"id\":\"C\",\"at\":[0,0.2,0]}\n"
                                 "{\"op\":\"line\",\"id\":\"l\",\"through\":[\"A\",\"B\"]}\n") +
                         c.line + "\n");
    const auto out = temp_path("pip.sqlite");
    const CliRun r = synth(script + " -o " + out);
    EXPECT_EQ(r.code, 1) << c.line;
    EXPECT_NE(r.out.find("pip.jsonl:5:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.line;
  }
}

TEST_F(SynthCli, UserOutsideTheSessionIsNamed) {
  const auto script = write_script("user.jsonl",
                                   "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0],\"user\":2}\n");
  const CliRun r = synth(script + " -o " + temp_path("user.sqlite"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("user.jsonl:1:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--users"), std::string::npos) << r.out;
  EXPECT_EQ(synth(script + " -o " + temp_path("user3.sqlite") + " --users 3").code, 0);
}

TEST_F(SynthCli, UsageErrorsExit2AndMissingFilesExit1) {
  const auto script = write_script("u.jsonl", "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\n");
  EXPECT_EQ(synth(script).code, 2);                                             // no -o
  EXPECT_EQ(synth(script + " -o " + temp_path("r.sqlite") + " --rate 0").code, 2);  // out of range
  EXPECT_EQ(synth(script + " -o " + temp_path("d.sqlite") + " --desktop --noise").code, 2);
  EXPECT_EQ(synth(script + " -o " + temp_path("x.sqlite") + " --bogus").code, 2);
  const CliRun missing = synth(temp_path("none.jsonl") + " -o " + temp_path("m.sqlite"));
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.out.find("cannot open"), std::string::npos) << missing.out;
  // An existing journal is never overwritten.
  const auto out = temp_path("exists.sqlite");
  ASSERT_EQ(synth(script + " -o " + out).code, 0);
  const CliRun again = synth(script + " -o " + out);
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.out.find("exists"), std::string::npos) << again.out;
}

TEST_F(SynthCli, EmptyScriptIsAnError) {
  const auto script = write_script("empty.jsonl", "# nothing\n\n");
  const CliRun r = synth(script + " -o " + temp_path("empty.sqlite"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("no command"), std::string::npos) << r.out;
}

}  // namespace
