#pragma once
// Shared helpers of the construction tests: run scene text through a
// Construction, read an object's output JSON by id, compare vectors, and run
// the c3d executable as a subprocess.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/scene_reader.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "c3d/core/vec.h"

namespace c3d::test {

/// Runs scene text (JSON Lines, as in a .jsonl file) through `c` with
/// read_scene; throws LineError on the first rejected line.
inline void run_scene(Construction& c, const std::string& scene) {
  std::istringstream in(scene);
  read_scene(in, [&](std::size_t, const nlohmann::json& command) { c.apply(command); });
}

/// Applies one command given as JSON text.
inline CommandOutcome apply(Construction& c, const std::string& command) {
  return c.apply(nlohmann::json::parse(command));
}

/// The output JSON (object_to_json) of the live object `id`; an empty object
/// and a test failure if there is none.
inline nlohmann::ordered_json object_json(const Construction& c, std::string_view id) {
  const auto v = c.find(id);
  if (!v) {
    ADD_FAILURE() << "no live object '" << id << "'";
    return nlohmann::ordered_json::object();
  }
  return object_to_json(c, *v);
}

/// [x, y, z] of a JSON array.
inline Vec3 to_vec(const nlohmann::ordered_json& j) {
  if (!j.is_array() || j.size() != 3) {
    ADD_FAILURE() << "not a vector: " << j.dump();
    return Vec3::Constant(std::nan(""));
  }
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

/// A construction built from scene text, with short accessors of its output.
struct Scene {
  Construction c;
  Scene() = default;
  explicit Scene(const std::string& text) { run_scene(c, text); }

  CommandOutcome apply(const std::string& command) { return test::apply(c, command); }
  nlohmann::ordered_json json(std::string_view id) const { return object_json(c, id); }
  bool defined(std::string_view id) const {
    const auto j = json(id);
    return j.contains("defined") && j["defined"].get<bool>();
  }
  std::string reason(std::string_view id) const {
    const auto j = json(id);
    return j.contains("reason") ? j["reason"].get<std::string>() : std::string();
  }
  /// A vector field of a defined object (NaN and a failure if absent).
  Vec3 vec(std::string_view id, const char* field) const {
    const auto j = json(id);
    if (!j.contains(field)) {
      ADD_FAILURE() << "'" << id << "' has no field '" << field << "': " << j.dump();
      return Vec3::Constant(std::nan(""));
    }
    return to_vec(j[field]);
  }
  double num(std::string_view id, const char* field) const {
    const auto j = json(id);
    if (!j.contains(field) || !j[field].is_number()) {
      ADD_FAILURE() << "'" << id << "' has no number '" << field << "': " << j.dump();
      return std::nan("");
    }
    return j[field].get<double>();
  }
  Vec3 point(std::string_view id) const { return vec(id, "point"); }
  double value(std::string_view id) const { return num(id, "value"); }
  std::string hash() const { return state_hash(c); }
  /// The computed value of a live, defined object.
  const Value& value_of(std::string_view id) const {
    const auto v = c.find(id);
    if (!v || !v->evaluation.defined())
      throw std::runtime_error("no defined object '" + std::string(id) + "'");
    return *v->evaluation.value;
  }
};

inline ::testing::AssertionResult vec_near(const char* a_expr, const char* b_expr,
                                           const char* tol_expr, const Vec3& a, const Vec3& b,
                                           double tol) {
  const double d = (a - b).lpNorm<Eigen::Infinity>();
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a_expr << " = [" << a.transpose() << "] and " << b_expr << " = [" << b.transpose()
         << "] differ by " << d << " (max coordinate) > " << tol_expr << " = " << tol;
}

/// Coordinatewise |a - b| <= tol.
#define EXPECT_VEC_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::c3d::test::vec_near, a, b, tol)
#define ASSERT_VEC_NEAR(a, b, tol) ASSERT_PRED_FORMAT3(::c3d::test::vec_near, a, b, tol)

/// A fresh directory under the system temp directory, removed on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("c3d_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes `bytes` to a file of this directory and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const auto p = path_ / name;
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Quotes a string for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) {
    if (ch == '\'') out += "'\\''";
    else out += ch;
  }
  return out + "'";
}

struct ProcessResult {
  int exit_code = -1;  // -1: did not exit normally
  std::string out, err;
};

/// Runs the c3d executable with `args` (already shell-quoted as needed),
/// capturing stdout and stderr through files of `dir`.
inline ProcessResult run_c3d(const std::string& args, const TempDir& dir) {
  static std::atomic<int> counter{0};
  const int n = counter++;
  const auto out = dir.path() / ("stdout_" + std::to_string(n));
  const auto err = dir.path() / ("stderr_" + std::to_string(n));
  const std::string cmd = shell_quote(C3D_BINARY) + " " + args + " >" + shell_quote(out.string()) +
                          " 2>" + shell_quote(err.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  ProcessResult r;
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

/// "P3", "N2_5": an id of a numbered object (built by appending, which also
/// keeps GCC 12's -Wrestrict false positive on "literal" + string away).
inline std::string name(const char* prefix, int i, const char* sep = nullptr, int j = 0) {
  std::string s(prefix);
  s += std::to_string(i);
  if (sep) {
    s += sep;
    s += std::to_string(j);
  }
  return s;
}

/// A point command line with coordinates printed to round-trip.
inline std::string pt(const std::string& id, const Vec3& v) {
  nlohmann::json j = {{"op", "point"}, {"id", id}};
  j["at"] = nlohmann::json::array({v.x(), v.y(), v.z()});
  return j.dump() + "\n";
}

/// A journal kept in memory (what a synthesis or an AR session writes, read
/// back by the test).
class MemoryJournalWriter final : public journal::JournalWriter {
 public:
  void write_header(const journal::SessionHeader& h) override { header = h; }
  void append(const journal::Record& r) override { records.push_back(r); }
  void append_checkpoint(const journal::Checkpoint&) override {}
  void flush() override {}

  journal::SessionHeader header;
  std::vector<journal::Record> records;
};

}  // namespace c3d::test
