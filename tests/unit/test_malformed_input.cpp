// Malformed scene lines, one test per class: the error names the line and the
// problem, the construction before the line is kept intact, and `c3d eval`
// reports "SCENE:LINE: message" on stderr with exit code 1 (2 for usage errors).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/core/seeded_random.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using test::ProcessResult;
using test::TempDir;

/// Seven lines: a comment, a blank line and five commands.
const std::string kPrefix =
    "# a scene whose line 8 is bad\n"
    "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\n"
    "\n"
    "{\"op\":\"point\",\"id\":\"B\",\"at\":[1,0,0]}\n"
    "{\"op\":\"point\",\"id\":\"C\",\"at\":[0,1,0]}\n"
    "{\"op\":\"circle\",\"id\":\"k\",\"through\":[\"A\",\"B\",\"C\"]}\n"
    "{\"op\":\"midpoint\",\"id\":\"M\",\"of\":[\"A\",\"B\"]}\n";
constexpr std::size_t kBadLine = 8;
const std::string kTrailer = "{\"op\":\"point\",\"id\":\"after\",\"at\":[9,9,9]}\n";

std::string hash_of(const std::string& scene) {
  Construction c;
  test::run_scene(c, scene);
  return state_hash(c);
}

/// Runs prefix + bad line + a valid trailing line in process and, if asked,
/// through the c3d executable; both must reject the bad line (number `line`) with a
/// message containing `message` and keep the construction of the prefix.
void check_rejected(bool through_cli, const std::string& bad, const std::string& message,
                    const std::string& prefix, std::size_t line) {
  const std::string scene = prefix + bad + "\n" + kTrailer;
  const std::string shown = bad.size() > 80 ? bad.substr(0, 80) + "..." : bad;
  SCOPED_TRACE("bad line: " + shown);
  // In process.
  const std::string expected_hash = hash_of(prefix);
  Construction c;
  try {
    test::run_scene(c, scene);
    ADD_FAILURE() << "the scene was accepted";
  } catch (const LineError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
        << "message '" << e.what() << "' lacks '" << message << "'";
  }
  EXPECT_EQ(state_hash(c), expected_hash) << "the construction before the line changed";
  EXPECT_FALSE(c.find("after")) << "lines after the rejected one were executed";
  if (!through_cli) return;
  // Through the executable.
  TempDir dir;
  const std::string path = dir.write("scene.jsonl", scene);
  const ProcessResult r = test::run_c3d("eval " + test::shell_quote(path), dir);
  EXPECT_EQ(r.exit_code, 1);
  const std::string where = path + ":" + std::to_string(line) + ": ";
  EXPECT_EQ(r.err.rfind(where, 0), 0u) << "stderr: " << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line on stderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out.substr(0, 200);
}

/// The bad line is rejected in process (every case: fast).
void expect_line_rejected(const std::string& bad, const std::string& message,
                          const std::string& prefix = kPrefix, std::size_t line = kBadLine) {
  check_rejected(false, bad, message, prefix, line);
}

/// ... and by the c3d executable too (one or two cases per class: a process
/// start costs tens of milliseconds).
void expect_line_rejected_everywhere(const std::string& bad, const std::string& message,
                                     const std::string& prefix = kPrefix,
                                     std::size_t line = kBadLine) {
  check_rejected(true, bad, message, prefix, line);
}

TEST(MalformedInput, BadJsonIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"point","at":[1,2,3])", "malformed JSON");
  expect_line_rejected(R"({op:"point"})", "malformed JSON");
  expect_line_rejected(R"({"op":"point","at":[1,2,3]} trailing)", "malformed JSON");
  expect_line_rejected(R"({"op":"point","at":[1,2,3],})", "malformed JSON");
  expect_line_rejected(R"({"op":"point","at":[1,2,3]}{"op":"point"})", "malformed JSON");
  expect_line_rejected("{\"op\":\"point\",\"id\":\"a\tb\"}", "malformed JSON");  // raw tab in string
}

TEST(MalformedInput, NonObjectsAreRejected) {
  expect_line_rejected_everywhere("[1,2,3]", "expected a JSON object with \"op\"");
  for (const char* line : {"\"point\"", "42", "null", "true", "[]"})
    expect_line_rejected(line, "expected a JSON object with \"op\"");
}

TEST(MalformedInput, MissingOrNonStringOpIsRejected) {
  expect_line_rejected_everywhere(R"({"id":"Z","at":[0,0,0]})", "the command has no \"op\"");
  expect_line_rejected("{}", "the command has no \"op\"");
  expect_line_rejected(R"({"op":5,"at":[0,0,0]})", "\"op\" must be a string");
  expect_line_rejected(R"({"op":null})", "\"op\" must be a string");
}

TEST(MalformedInput, UnknownOpIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"pointt","at":[0,0,0]})", "unknown op 'pointt'");
  expect_line_rejected(R"({"op":"","at":[0,0,0]})", "unknown op ''");
  expect_line_rejected(R"({"op":"Point","at":[0,0,0]})", "unknown op 'Point'");
}

TEST(MalformedInput, UnknownFieldIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"point","id":"Z","at":[0,0,0],"colour":"#ffffff"})",
                       "unknown field 'colour' for op 'point'");
  expect_line_rejected(R"({"op":"sphere","center":"A","radius":1,"diameter":2})",
                       "unknown field 'diameter' for op 'sphere'");
  expect_line_rejected(R"({"op":"delete","id":"A","cascade":false})",
                       "unknown field 'cascade' for op 'delete'");
}

TEST(MalformedInput, WrongTypesAreRejected) {
  // A string where a number belongs.
  expect_line_rejected_everywhere(R"({"op":"point","at":["1",2,3]})",
                       "field 'at': expected numbers, got a string");
  expect_line_rejected(R"({"op":"sphere","center":"A","radius":"2"})",
                       "field 'radius': expected a number, got a string");
  // A number where an id belongs.
  expect_line_rejected(R"({"op":"line","through":[1,2]})",
                       "field 'through': expected the id of an object, got a number");
  expect_line_rejected(R"({"op":"sphere","center":7,"radius":1})",
                       "field 'center': expected the id of an object, got a number");
  // Other shapes.
  expect_line_rejected(R"({"op":"point","at":{"x":1,"y":2,"z":3}})",
                       "field 'at': expected a vector [x, y, z], got an object");
  expect_line_rejected(R"({"op":"line","through":"A"})",
                       "field 'through': expected a list of object ids, got a string");
  expect_line_rejected(R"({"op":"point","at":[0,0,0],"visible":1})", "field 'visible'");
  expect_line_rejected(R"({"op":"point","at":[0,0,0],"layer":1.5})", "field 'layer'");
  expect_line_rejected(R"({"op":"point","id":5,"at":[0,0,0]})", "field 'id': expected a string");
  expect_line_rejected(R"({"op":"common_tangent","circles":["k","k"],"index":"0"})",
                       "field 'index': expected an integer, got a string");
  expect_line_rejected(R"({"op":"move","id":"A","to":"B"})", "field 'to'");
}

TEST(MalformedInput, ShortAndLongVectorsAreRejected) {
  expect_line_rejected_everywhere(R"({"op":"point","at":[1,2]})",
                       "field 'at': expected a vector [x, y, z] of 3 numbers, got 2 entries");
  expect_line_rejected(R"({"op":"point","at":[1,2,3,4]})", "got 4 entries");
  expect_line_rejected(R"({"op":"point","at":[]})", "got 0 entries");
  expect_line_rejected(R"({"op":"line","through":["A"]})",
                       "field 'through': expected 2 object ids, got 1");
  expect_line_rejected(R"({"op":"plane","through":["A","B","C","M"]})",
                       "field 'through': expected 3 object ids, got 4");
  expect_line_rejected(R"({"op":"point_on","object":"k","uv":[0.5]})", "field 'uv'");
}

TEST(MalformedInput, NonFiniteNumbersAreRejected) {
  expect_line_rejected_everywhere(R"({"op":"point","at":[NaN,0,0]})", "malformed JSON");
  expect_line_rejected(R"({"op":"point","at":[Infinity,0,0]})", "malformed JSON");
  expect_line_rejected(R"({"op":"point","at":[-Infinity,0,0]})", "malformed JSON");
  expect_line_rejected(R"({"op":"point","at":[nan,0,0]})", "malformed JSON");
  // Overflowing literals: valid JSON syntax, but not a double.
  expect_line_rejected_everywhere(R"({"op":"point","at":[1e999,0,0]})", "1e999");
  expect_line_rejected(R"({"op":"point","at":[0,-1e999,0]})", "-1e999");
  expect_line_rejected(R"({"op":"sphere","center":"A","radius":1e400})", "1e400");
}

TEST(MalformedInput, UnknownReferenceIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"line","through":["A","Z"]})",
                       "field 'through': no object has the id 'Z'");
  expect_line_rejected(R"({"op":"sphere","center":"","radius":1})", "no object has the id ''");
  expect_line_rejected(R"({"op":"delete","id":"nothing"})", "no object has the id 'nothing'");
  // A deleted object cannot be referenced.
  expect_line_rejected(R"({"op":"line","through":["A","C"]})", "no object has the id 'C'",
                       kPrefix + "{\"op\":\"delete\",\"id\":\"C\"}\n", kBadLine + 1);
}

TEST(MalformedInput, WrongKindReferenceIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"line","through":["A","k"]})",
                       "field 'through': 'k' is a circle, expected a point");
  expect_line_rejected(R"({"op":"tangent","curve":"A","point":"A"})",
                       "field 'curve': 'A' is a point, expected a");
  expect_line_rejected(R"({"op":"volume","of":"k"})", "field 'of': 'k' is a circle, expected a");
  expect_line_rejected(R"({"op":"common_tangent","circles":["k","M"]})",
                       "field 'circles': 'M' is a point, expected a circle");
}

TEST(MalformedInput, DuplicateIdIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"point","id":"A","at":[5,5,5]})", "duplicate id 'A'");
  expect_line_rejected(R"({"op":"midpoint","id":"k","of":["A","B"]})", "duplicate id 'k'");
}

TEST(MalformedInput, InvalidIdIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"point","id":"1abc","at":[0,0,0]})", "invalid id '1abc'");
  expect_line_rejected(R"({"op":"point","id":"a-b","at":[0,0,0]})", "invalid id 'a-b'");
  expect_line_rejected(R"({"op":"point","id":"","at":[0,0,0]})", "invalid id ''");
  expect_line_rejected(R"({"op":"point","id":"a b","at":[0,0,0]})", "invalid id 'a b'");
  expect_line_rejected(R"({"op":"point","id":"\u00e9","at":[0,0,0]})", "invalid id");
  expect_line_rejected(R"({"op":"point","id":")" + std::string(65, 'x') + R"(","at":[0,0,0]})",
                       "invalid id");
}

TEST(MalformedInput, RadiusThatIsNotPositiveIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"sphere","center":"A","radius":0})",
                       "field 'radius': 0 is out of range: it must be greater than 0");
  expect_line_rejected(R"({"op":"sphere","center":"A","radius":-1})",
                       "field 'radius': -1 is out of range: it must be greater than 0");
  expect_line_rejected(R"({"op":"cylinder","axis":["A","B"],"radius":-0.5})",
                       "field 'radius': -0.5 is out of range");
  expect_line_rejected(R"({"op":"cone","apex":"A","base_center":"B","radius":0})",
                       "field 'radius': 0 is out of range");
  expect_line_rejected(R"({"op":"set","id":"k","radius":1})", "has no settable field 'radius'");
}

TEST(MalformedInput, DegreeTooHighIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"bspline","control":["A","B","C"],"degree":3})",
                       "field 'degree': degree 3 needs at least 4 control points, got 3");
  expect_line_rejected(R"({"op":"bspline","control":["A","B","C","M"],"degree":26})",
                       "field 'degree': 26 is out of range 1..25");
  expect_line_rejected(R"({"op":"bspline","control":["A","B"],"degree":0})",
                       "field 'degree': 0 is out of range");
  expect_line_rejected(
      R"({"op":"nurbs_surface","control":[["A","B"],["C","M"]],"degree_u":2})",
      "field 'degree_u': degree 2 needs at least 3 rows of control points, got 2");
  expect_line_rejected(R"({"op":"common_tangent","circles":["k","k"],"index":4})",
                       "field 'index': 4 is out of range 0..3");
  expect_line_rejected(R"({"op":"bspline","control":["A"]})",
                       "field 'control': expected 2 to 1000 object ids, got 1");
}

TEST(MalformedInput, AbsurdNestingIsRejected) {
  auto nested = [](int depth) {
    return R"({"op":"point","at":)" + std::string(depth, '[') + std::string(depth, ']') + "}";
  };
  expect_line_rejected_everywhere(nested(100), "nested too deeply");
  expect_line_rejected_everywhere(nested(100000), "nested too deeply");
  std::string objects = R"({"op":"point","at":[0,0,0],"x":)";
  for (int i = 0; i < 100; ++i) objects += R"({"a":)";
  objects += "1" + std::string(100, '}') + "}";
  expect_line_rejected(objects, "nested too deeply");
}

TEST(MalformedInput, VeryLongLineIsRejected) {
  const std::string two_mb =
      R"({"op":"point","at":[0,0,0],"note":")" + std::string(2 << 20, 'a') + "\"}";
  expect_line_rejected_everywhere(two_mb, "the line is too long");
  // A long line that is nothing but a number list.
  std::string numbers = R"({"op":"point","at":[0)";
  while (numbers.size() < (2u << 20)) numbers += ",0";
  expect_line_rejected(numbers + "]}", "the line is too long");
}

TEST(MalformedInput, BinaryGarbageIsRejected) {
  c3d::SeededRandom random(20240611);
  std::string garbage(4096, '\0');
  for (char& ch : garbage) {
    ch = static_cast<char>(random.next() & 0xFF);
    if (ch == '\n') ch = '\x01';
  }
  garbage[0] = '\0';
  garbage[100] = '\0';
  expect_line_rejected_everywhere(garbage, "the line is not text");
  expect_line_rejected("{\"op\":\"point\",\"at\":[0,0,0]}" + std::string(1, '\0'), "the line is not text");
  expect_line_rejected("{\"op\":\"point\",\"id\":\"\xff\xfe\",\"at\":[0,0,0]}", "the line is not text");
  expect_line_rejected("\xc3\x28", "the line is not text");  // invalid UTF-8 sequence
}

TEST(MalformedInput, MovingADependentObjectIsRejected) {
  expect_line_rejected_everywhere(R"({"op":"move","id":"M","to":[1,1,1]})",
                       "'M' is a point made by 'midpoint'; only free and glued points can be moved");
  expect_line_rejected(R"({"op":"move","id":"k","to":[1,1,1]})",
                       "'k' is a circle made by 'circle'; only free and glued points can be moved");
}

TEST(MalformedInput, UndoWithNothingToUndoIsRejected) {
  // The prefix has five commands: five undos take them all back; the sixth fails.
  std::string undos;
  for (int i = 0; i < 5; ++i) undos += "{\"op\":\"undo\"}\n";
  expect_line_rejected_everywhere(R"({"op":"undo"})", "nothing to undo", kPrefix + undos, kBadLine + 5);
  expect_line_rejected(R"({"op":"undo"})", "nothing to undo", "", 1);
  expect_line_rejected(R"({"op":"redo"})", "nothing to redo");
}

TEST(MalformedInput, CommentsAndBlankLinesAreSkippedAndCounted) {
  const std::string scene =
      "# comment\n"
      "\n"
      "   \t  \n"
      "   # indented comment with {\"op\":\"bogus\"}\n"
      "\t# tab-indented comment\n"
      "{\"op\":\"point\",\"id\":\"A\",\"at\":[0,0,0]}\r\n"  // CRLF
      "#{\"op\":\"point\",\"id\":\"A\",\"at\":[1,1,1]}\n"
      "  {\"op\":\"point\",\"id\":\"B\",\"at\":[1,0,0]}  \n"
      "\r\n"
      "{\"op\":\"line\",\"id\":\"l\",\"through\":[\"A\",\"B\"]}";  // no final newline
  Construction c;
  test::run_scene(c, scene);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_TRUE(c.find("l"));
  // Line numbers count every physical line, skipped or not.
  expect_line_rejected_everywhere(R"({"op":"point","id":"A","at":[0,0,0]})", "duplicate id 'A'",
                       scene + "\n# one more comment\n", 12);
  // A scene of nothing but comments is an empty construction.
  Construction empty;
  test::run_scene(empty, "# nothing\n\n   \n# here\n");
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(state_hash(empty), state_hash(Construction{}));
}

TEST(MalformedInput, UsageErrorsExitWithTwo) {
  TempDir dir;
  const std::string scene = dir.write("ok.jsonl", kPrefix);
  for (const std::string& args :
       {std::string(""), std::string("eval"), std::string("frobnicate"),
        "eval --bogus " + test::shell_quote(scene), "eval --hash --summary " + test::shell_quote(scene),
        "eval " + test::shell_quote(scene) + " extra_argument"}) {
    const ProcessResult r = test::run_c3d(args, dir);
    EXPECT_EQ(r.exit_code, 2) << "c3d " << args << "\nstderr: " << r.err;
    EXPECT_FALSE(r.err.empty()) << "c3d " << args;
    EXPECT_TRUE(r.out.empty()) << "c3d " << args;
  }
  // Not usage errors: a missing file exits 1, a good scene 0.
  const ProcessResult missing = test::run_c3d("eval " + test::shell_quote(scene + ".missing"), dir);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos) << missing.err;
  const ProcessResult ok = test::run_c3d("eval " + test::shell_quote(scene), dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(ok.err.empty()) << ok.err;
  EXPECT_EQ(nlohmann::json::parse(ok.out)["objects"].size(), 5u);
}

}  // namespace
}  // namespace c3d
