#pragma once
// Running the AR tools from the tests: a command line through the shell with
// its exit code and output, whether a program is installed (Xvfb, xdotool),
// and the path of c3d-ar.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace c3d::ar::test {

inline const std::string kArTool = std::string(C3D_BINARY_DIR) + "/bin/c3d-ar";

struct ToolRun {
  int code;         // the exit code; -1: did not exit normally
  std::string out;  // stdout and stderr together
};

/// Runs `command` with /bin/sh, stderr into stdout.
inline ToolRun run_tool(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "cannot run " + command};
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Whether `program` is on the PATH.
inline bool has_program(const std::string& program) {
  return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

/// `command` on a free display of a new X server (xvfb-run -a), for the window paths.
inline std::string under_xvfb(const std::string& command) { return "xvfb-run -a " + command; }

}  // namespace c3d::ar::test
