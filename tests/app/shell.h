#pragma once
// The parallax command run as a user runs it, from the tests of tests/app: its exit code and what
// it printed (stdout and stderr together).
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace parallax::app_testing {

struct Result {
  int code = -1;  // the exit code; -1 for a death by a signal (a crash)
  std::string output;
};

inline Result shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline Result parallax(const std::string& args) {
  return shell(std::string(PARALLAX_BINARY) + " " + args);
}

// A shipped scene by name: validation/cases/<name>.yaml.
inline std::string scene(const std::string& name) {
  return std::string(PARALLAX_SOURCE_DIR) + "/validation/cases/" + name + ".yaml";
}

}  // namespace parallax::app_testing
