// Determinism: the same scene gives the same state hash in process and in
// separate c3d processes; `c3d eval` prints JSON whose numbers round-trip to
// the kernel's doubles bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "test_helpers.h"

namespace c3d {
namespace {

using test::ProcessResult;
using test::TempDir;

/// A scene touching every elementary operation, with edits, an undefined
/// object and numbers that do not print short (thirds, square roots).
const std::string kScene = R"(# determinism scene
{"op":"point","id":"A","at":[0.1,0.2,0.30000000000000004]}
{"op":"point","id":"B","at":[3.3333333333333335,-1.4142135623730951,0.5]}
{"op":"point","id":"C","at":[-0.7,2.718281828459045,1.1]}
{"op":"point","id":"D","at":[1e-7,-2.5e-3,6.02214076e2]}
{"op":"point","at":[1,1,1]}
{"op":"midpoint","id":"M","of":["A","B"]}
{"op":"line","id":"l","through":["A","B"]}
{"op":"plane","id":"p","through":["A","B","C"]}
{"op":"symmetry_plane","id":"sp","of":["A","C"]}
{"op":"plane_normal_to_line","id":"pn","line":"l","point":"C"}
{"op":"line_normal_to_plane","id":"ln","plane":"p","point":"M"}
{"op":"line","id":"l2","through":["A","C"]}
{"op":"angle_bisector","id":"bis","lines":["l","l2"]}
{"op":"circle","id":"k","through":["A","B","C"]}
{"op":"circle","id":"k2","center":"C","point":"obj1","plane_point":"A"}
{"op":"point_on","id":"G","object":"k","near":[2,2,2]}
{"op":"tangent","id":"t","curve":"k","point":"G"}
{"op":"ellipse","id":"e","center":"M","major":"C","minor":"B"}
{"op":"point_on","id":"Ge","object":"e","t":1.2345}
{"op":"sphere","id":"s","center":"A","point":"C"}
{"op":"point_on","id":"Gs","object":"s","near":[5,-3,2]}
{"op":"surface_normal","id":"sn","surface":"s","point":"Gs"}
{"op":"tangent_plane","id":"tp","surface":"s","point":"Gs"}
{"op":"cylinder","id":"cyl","axis":["A","B"],"radius":0.7}
{"op":"cone","id":"cone","apex":"C","base_center":"A","point":"B"}
{"op":"cuboid","id":"box","corner":"A","opposite":"C"}
{"op":"point_on","id":"Gb","object":"box","near":[0,0,5]}
{"op":"bspline","id":"bs","control":["A","B","C","obj1","M"]}
{"op":"interpolate","id":"ip","through":["A","B","C","obj1"]}
{"op":"point_on","id":"Gi","object":"ip","near":[1,0,1]}
{"op":"point","id":"Q00","at":[0,0,0]}
{"op":"point","id":"Q01","at":[0,1,0.2]}
{"op":"point","id":"Q10","at":[1,0,0.1]}
{"op":"point","id":"Q11","at":[1,1,0.7]}
{"op":"point","id":"Q20","at":[2,0,-0.3]}
{"op":"point","id":"Q21","at":[2,1,0.4]}
{"op":"nurbs_surface","id":"ns","control":[["Q00","Q01"],["Q10","Q11"],["Q20","Q21"]],"degree_u":2,"degree_v":1,"weights":[[1,1],[0.5,2],[1,1]]}
{"op":"interpolate_surface","id":"is","through":[["Q00","Q01"],["Q10","Q11"],["Q20","Q21"]]}
{"op":"point_on","id":"Gn","object":"ns","uv":[0.3,0.6]}
{"op":"circle","id":"c1","center":"Q00","point":"Q10","plane_point":"Q01"}
{"op":"point","id":"E","at":[3,0,0.3]}
{"op":"point","id":"F","at":[3.5,0,0.35]}
{"op":"point","id":"H","at":[3,1,0.5]}
{"op":"circle","id":"c2","center":"E","point":"F","plane_point":"H"}
{"op":"common_tangent","id":"ct","circles":["c1","c2"],"index":1}
{"op":"distance","id":"d1","of":["A","l2"]}
{"op":"distance","id":"d2","of":["l","pn"]}
{"op":"distance","id":"d3","of":["D","s"]}
{"op":"distance","id":"d4","of":["D","box"]}
{"op":"angle","id":"a1","of":["l","l2"]}
{"op":"angle","id":"a2","of":["p","l2"]}
{"op":"length","id":"len","of":"bs"}
{"op":"area","id":"ar","of":"cone"}
{"op":"volume","id":"vol","of":"cyl"}
{"op":"line","id":"bad","through":["A","A"]}
{"op":"move","id":"B","to":[3.1,-1.2,0.45]}
{"op":"move","id":"G","to":[-1,3,0.5]}
{"op":"set","id":"s","radius":1.7320508075688772}
{"op":"set","id":"ct","index":0}
{"op":"delete","id":"D"}
{"op":"undo"}
{"op":"undo"}
{"op":"redo"}
{"op":"set","id":"M","visible":false,"layer":4,"color":"#12abEF"}
)";

std::string in_process_hash(const std::string& scene) {
  Construction c;
  test::run_scene(c, scene);
  return state_hash(c);
}

/// Number tokens of a JSON text in document order (skipping strings).
std::vector<std::string> number_tokens(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    const char ch = text[i];
    if (ch == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      ++i;
    } else if (ch == '-' || (ch >= '0' && ch <= '9')) {
      std::size_t j = i;
      while (j < text.size() && std::strchr("+-.eE0123456789", text[j]) && text[j] != '\0') ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

/// Every number of a JSON document in document order.
void collect_numbers(const nlohmann::ordered_json& j, std::vector<double>& out) {
  if (j.is_number()) out.push_back(j.get<double>());
  else if (j.is_array() || j.is_object())
    for (const auto& e : j) collect_numbers(e, out);
}

/// Structural equality with doubles compared bit for bit (so 0.0 != -0.0).
::testing::AssertionResult same_bits(const nlohmann::ordered_json& a,
                                     const nlohmann::ordered_json& b, const std::string& path) {
  if (a.type() != b.type())
    return ::testing::AssertionFailure() << path << ": " << a.type_name() << " vs " << b.type_name();
  if (a.is_number_float()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (std::bit_cast<uint64_t>(x) != std::bit_cast<uint64_t>(y))
      return ::testing::AssertionFailure() << path << ": " << x << " vs " << y << " (bits differ)";
    return ::testing::AssertionSuccess();
  }
  if (a.is_object()) {
    if (a.size() != b.size()) return ::testing::AssertionFailure() << path << ": sizes differ";
    auto ia = a.begin();
    auto ib = b.begin();
    for (; ia != a.end(); ++ia, ++ib) {
      if (ia.key() != ib.key())
        return ::testing::AssertionFailure() << path << ": key " << ia.key() << " vs " << ib.key();
      if (auto r = same_bits(ia.value(), ib.value(), path + "." + ia.key()); !r) return r;
    }
    return ::testing::AssertionSuccess();
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return ::testing::AssertionFailure() << path << ": sizes differ";
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto r = same_bits(a[i], b[i], path + "[" + std::to_string(i) + "]"); !r) return r;
    return ::testing::AssertionSuccess();
  }
  if (a != b) return ::testing::AssertionFailure() << path << ": " << a.dump() << " vs " << b.dump();
  return ::testing::AssertionSuccess();
}

TEST(Determinism, SameSceneGivesTheSameHashTwiceInProcess) {
  Construction c1, c2;
  test::run_scene(c1, kScene);
  test::run_scene(c2, kScene);
  EXPECT_EQ(c1.size(), c2.size());
  EXPECT_EQ(canonical_serialization(c1), canonical_serialization(c2));
  EXPECT_EQ(state_hash(c1), state_hash(c2));
  EXPECT_EQ(construction_to_text(c1), construction_to_text(c2));
  // The hash is a lower-case hex SHA-256.
  const std::string h = state_hash(c1);
  ASSERT_EQ(h.size(), 64u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex(canonical_serialization(c1)), h);
  // The scene is what it should be: everything but `bad` defined.
  for (const auto& o : c1.objects())
    EXPECT_EQ(o.evaluation.defined(), o.definition.id != "bad")
        << o.definition.id << ": " << o.evaluation.reason;
}

TEST(Determinism, HashDoesNotDependOnKeyOrderWhitespaceOrLineEndings) {
  const std::string a = "{\"op\":\"point\",\"id\":\"A\",\"at\":[1,2,3]}\n"
                        "{\"op\":\"sphere\",\"id\":\"s\",\"center\":\"A\",\"radius\":2}\n";
  const std::string b = "  { \"at\" : [ 1.0, 2e0, 30e-1 ] , \"id\":\"A\", \"op\":\"point\" }\r\n"
                        "# a comment\r\n"
                        "{\"radius\":2.0,\"center\":\"A\",\"op\":\"sphere\",\"id\":\"s\"}";
  EXPECT_EQ(in_process_hash(a), in_process_hash(b));
}

TEST(Determinism, HashSeesEveryBitAndTheUndoPosition) {
  const double x = 0.1;
  auto scene = [](double v) {
    nlohmann::json j = {{"op", "point"}, {"id", "A"}};
    j["at"] = nlohmann::json::array({v, 0.0, 0.0});
    return j.dump() + "\n" + R"({"op":"sphere","id":"s","center":"A","radius":1})" "\n";
  };
  EXPECT_NE(in_process_hash(scene(x)), in_process_hash(scene(std::nextafter(x, 1.0))));
  EXPECT_NE(in_process_hash(scene(0.0)), in_process_hash(scene(-0.0)));
  // Same objects, different history position: different states.
  const std::string later = scene(x) + R"({"op":"point","id":"Z","at":[0,0,0]})" "\n" +
                            R"({"op":"delete","id":"Z"})" "\n";
  Construction c;
  test::run_scene(c, later);
  EXPECT_EQ(construction_to_text(c), [&] {
    Construction d;
    test::run_scene(d, scene(x));
    return construction_to_text(d);
  }());
  EXPECT_NE(state_hash(c), in_process_hash(scene(x)));
}

TEST(Determinism, SeparateProcessesGiveTheInProcessHash) {
  TempDir dir;
  const std::string path = dir.write("scene.jsonl", kScene);
  const std::string expected = in_process_hash(kScene);
  const ProcessResult first = test::run_c3d("eval --hash " + test::shell_quote(path), dir);
  const ProcessResult second = test::run_c3d("eval --hash " + test::shell_quote(path), dir);
  EXPECT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(first.out, expected + "\n");
  EXPECT_EQ(second.out, first.out);
  EXPECT_TRUE(first.err.empty()) << first.err;
}

TEST(Determinism, EvalOutputIsJsonWhoseDoublesRoundTrip) {
  TempDir dir;
  const std::string path = dir.write("scene.jsonl", kScene);
  Construction c;
  test::run_scene(c, kScene);
  const ProcessResult r = test::run_c3d("eval " + test::shell_quote(path), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The printed document is the in-process text, byte for byte.
  EXPECT_EQ(r.out, construction_to_text(c));

  const auto printed = nlohmann::ordered_json::parse(r.out);
  const auto expected = construction_to_json(c);
  ASSERT_TRUE(printed.contains("objects"));
  ASSERT_EQ(printed["objects"].size(), c.size());
  EXPECT_TRUE(same_bits(printed, expected, "$"));

  // Independently of the JSON library: every number token parsed with strtod
  // is the in-process double, bit for bit, in document order.
  const std::vector<std::string> tokens = number_tokens(r.out);
  std::vector<double> values;
  collect_numbers(expected, values);
  ASSERT_EQ(tokens.size(), values.size());
  ASSERT_GT(values.size(), 300u);
  int non_short = 0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    char* end = nullptr;
    const double d = std::strtod(tokens[i].c_str(), &end);
    EXPECT_EQ(*end, '\0') << tokens[i];
    EXPECT_EQ(std::bit_cast<uint64_t>(d), std::bit_cast<uint64_t>(values[i]))
        << "token " << i << " '" << tokens[i] << "' vs " << values[i];
    EXPECT_TRUE(std::isfinite(d)) << tokens[i];
    non_short += tokens[i].size() >= 17;
  }
  EXPECT_GT(non_short, 100);  // the scene does exercise full-precision numbers

  // The per-object documents agree with object_to_json of the live objects.
  const auto views = c.objects();
  for (std::size_t i = 0; i < views.size(); ++i)
    EXPECT_TRUE(same_bits(printed["objects"][i], object_to_json(c, views[i]),
                          "objects[" + std::to_string(i) + "]"));
}

TEST(Determinism, SummaryAndHashModesAgreeAcrossRuns) {
  TempDir dir;
  const std::string path = dir.write("scene.jsonl", kScene);
  const ProcessResult a = test::run_c3d("eval --summary " + test::shell_quote(path), dir);
  const ProcessResult b = test::run_c3d("eval --summary " + test::shell_quote(path), dir);
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  Construction c;
  test::run_scene(c, kScene);
  std::size_t lines = 0;
  for (char ch : a.out) lines += ch == '\n';
  EXPECT_EQ(lines, c.size());
}

}  // namespace
}  // namespace c3d
