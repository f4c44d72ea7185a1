// The operation table of docs/interaction.md ("The menus and what to select")
// is what `c3d ops --markdown` makes from the registry, so the two cannot
// drift; `c3d ops` lists every operation with its title and defaults.
#include <gtest/gtest.h>

#include <filesystem>

#include "c3d/core/interaction/menu_table.h"
#include "c3d/core/operation_registry.h"
#include "test_helpers.h"

namespace c3d {
namespace {

const char* const kStart = "declaration order; \"a × kind\" is a list of that many objects.\n";
const char* const kEnd = "\n## How a student builds each object";

TEST(OperationDocs, TheMenuTablesOfInteractionMdAreTheGeneratedOnes) {
  const std::string doc = test::read_file(std::filesystem::path(C3D_SOURCE_DIR) / "docs" / "interaction.md");
  const auto start = doc.find(kStart);
  const auto end = doc.find(kEnd);
  ASSERT_NE(start, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string in_doc = doc.substr(start + std::string(kStart).size(), end - start - std::string(kStart).size());
  const std::string generated = interaction::menu_tables_markdown(interaction::PipLayout());
  EXPECT_EQ(in_doc, generated) << "docs/interaction.md is not what the registry gives: replace its menu tables with "
                                  "the output of `build/bin/c3d ops --markdown`";
  test::TempDir dir;
  const test::ProcessResult r = test::run_c3d("ops --markdown", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, generated);
}

TEST(OperationDocs, OpsListsEveryOperationWithItsTitleAndDefaults) {
  test::TempDir dir;
  const test::ProcessResult r = test::run_c3d("ops", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const auto& op : OperationRegistry::builtin().all()) {
    EXPECT_FALSE(op->title.empty()) << op->name;
    EXPECT_NE(r.out.find(op->name + "\t" + op->title + "\t"), std::string::npos) << op->name;
  }
  EXPECT_EQ(OperationRegistry::builtin().find("curvature_circle")->title, "curvature circle");
  EXPECT_EQ(OperationRegistry::builtin().find("frenet_frame")->title, "Frenet frame");
  EXPECT_NE(r.out.find("angle? = 720"), std::string::npos) << r.out;  // the helix
  EXPECT_NE(r.out.find("degree? = 3"), std::string::npos) << r.out;   // the bspline
}

}  // namespace
}  // namespace c3d
