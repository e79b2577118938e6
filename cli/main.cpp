// brdfgen: generate, compile, run and check BRDF shader includes.
#include <fmt/core.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string_view>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "conformance/backends/backend.h"
#include "gen/io.h"
#include "gen/version.h"
#include "model/error.h"

namespace {

// Messages echo user input (a preset name, a path): control characters are shown as \xNN so
// that an error stays one line and cannot drive the terminal.
std::string printable(std::string_view s) {
  std::string out;
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7f)
      out += fmt::format("\\x{:02x}", c);
    else
      out += static_cast<char>(c);
  }
  return out;
}

void error(std::string_view prefix, std::string_view what) {
  std::fflush(stdout);
  fmt::print(stderr, "brdfgen: {}{}\n", prefix, printable(what));
}

}  // namespace

int main(int argc, char** argv) {
  brdfgen::installOutputCleanupOnSignals();
  CLI::App app{"brdfgen: BRDF shader includes for direct light, generated, compiled and checked"};
  app.set_version_flag("--version", brdfgen::kVersion);
  app.require_subcommand(1);
  brdfgen::cli::Runner run;
  brdfgen::cli::defineCommands(app, run);
  // The first word that is not an option must be a command (CLI11 alone would say "A
  // subcommand is required").
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == word;
    }
    if (!known) {
      error("error: ", "unknown command '" + word + "'; commands are: " + names + " (brdfgen --help)");
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    error("error: ", std::string(e.what()) + "; see brdfgen --help");
    return 2;
  }
  try {
    // The one rule for file options (cli/file_options.h), before any work.
    for (const CLI::App* sub : app.get_subcommands()) brdfgen::cli::checkFileOptions(*sub);
    const int status = run();
    // stdout is an output too: a report that did not reach it is an error, not a pass.
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
      const int err = errno;
      std::clearerr(stdout);
      error("error: ", std::string("cannot write to standard output: ") + std::strerror(err ? err : EIO) +
                           "; redirect it to a writable file");
      return 2;
    }
    return status;
  } catch (const brdfgen::backends::DeviceFailure& e) {
    // The watchdog fired or the device was lost: a failed run (exit 1). The driver's threads
    // may still be running the kernel, so skip exit-time destructors (the backend already
    // abandoned the device; outputs are only ever renamed into place complete).
    error("FAIL: ", e.what());
    std::fflush(stderr);
    std::_Exit(1);
  } catch (const brdfgen::UserError& e) {
    error("error: ", e.what());
    return 2;
  } catch (const std::exception& e) {
    error("internal error: ", e.what());
    return 2;  // an error; 3 means nothing ran (every run skipped)
  }
}
