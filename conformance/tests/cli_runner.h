// Runs the brdfgen CLI as a user would, capturing exit status, stdout and stderr.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace brdfgen::testing {

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The binary under test: the build's brdfgen, or $BRDFGEN_CLI_UNDER_TEST (e.g. an older
// build, to see a new test fail against it, or a sanitizer build's).
inline std::string cliPath() {
  const char* other = std::getenv("BRDFGEN_CLI_UNDER_TEST");
  return other && *other ? other : BRDFGEN_CLI;
}

// `env` is prefixed to the command line (VAR=value ...).
inline CliResult runCli(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string out = (dir / ("brdfgen_out_" + tag)).string(), err = (dir / ("brdfgen_err_" + tag)).string();
  const std::string cmd = env + " '" + cliPath() + "' " + args + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace brdfgen::testing
