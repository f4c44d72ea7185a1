#include <iostream>
#include <memory>

#include "ar_commands.h"
#include "c3d/ar_runtime/rig_sheet.h"

namespace c3d::ar::tools {
namespace {

struct PrintRigArgs {
  std::string rig, out, page = "a4";
};

int print_rig(const PrintRigArgs& a) {
  try {
    SheetOptions o;
    o.page = a.page;
    for (const auto& f : write_rig_sheet(read_rig_file(a.rig), a.out, o)) std::cout << "wrote " << f << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "c3d-ar print-rig: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Runner add_print_rig_command(CLI::App& app) {
  auto a = std::make_shared<PrintRigArgs>();
  CLI::App* cmd = app.add_subcommand("print-rig", "Printable tags of a rig at true scale (SVG pages in mm)");
  cmd->add_option("rig", a->rig, "Rig file (JSON, docs/ar.md)")->required();
  cmd->add_option("-o,--out", a->out, "SHEET.svg (several pages: SHEET-1.svg, SHEET-2.svg, ...)")->required();
  cmd->add_option("--page", a->page, "a4 (default) or letter")->check(CLI::IsMember({"a4", "letter"}));
  return [a] { return print_rig(*a); };
}

}  // namespace c3d::ar::tools
