#pragma once
// Running commands from the editor and CLI tests: a shell command or the seedwood executable under test,
// with what it printed.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace seedwood_test {

/// What a command did: its exit code (-1 if it did not exit normally) and stdout + stderr together.
struct Outcome {
  int code = -1;
  std::string out;
};

/// Runs `command` through the shell, stdout and stderr together.
inline Outcome runCommand(const std::string& command) {
  Outcome r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Runs the seedwood executable under test (SEEDWOOD_EXE) with `args`, shell-quoted by the caller.
inline Outcome runSeedwood(const std::string& args) { return runCommand(std::string("'") + SEEDWOOD_EXE + "' " + args); }

/// A file of the shipped presets, by its path below presets/.
inline std::string preset(const std::string& rel) { return std::string(SEEDWOOD_PRESETS_DIR) + "/" + rel; }

}  // namespace seedwood_test
