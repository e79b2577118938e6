// brdfgen: generate, compile, run and check BRDF shader includes.
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "gen/cli/commands.h"
#include "gen/cli/options.h"
#include "gen/error.h"
#include "gen/version.h"

int main(int argc, char** argv) {
  CLI::App app{"brdfgen: BRDF shader includes for direct light, generated, compiled and checked"};
  app.set_version_flag("--version", brdfgen::kVersion);
  app.require_subcommand(1);
  brdfgen::cli::Runner run;
  brdfgen::cli::addEmit(app, run);
  brdfgen::cli::addList(app, run);
  brdfgen::cli::addCheck(app, run);
  brdfgen::cli::addDevices(app, run);
  brdfgen::cli::addVectors(app, run);
  brdfgen::cli::addCompare(app, run);
  brdfgen::cli::addCompile(app, run);
  brdfgen::cli::addGolden(app, run);
  brdfgen::cli::addProperties(app, run);
  brdfgen::cli::addRender(app, run);
  app.footer(brdfgen::cli::kExitCodesHelp);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_footer().empty())
      sub->footer(sub->get_name() == "compile" || sub->get_name() == "golden" || sub->get_name() == "compare"
                      ? "Exit status: 0 done and every check passed; 1 a check failed; 2 bad input or error (one "
                        "line on stderr, nothing written)."
                      : "Exit status: 0 done; 2 bad input or error (one line on stderr, nothing written).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "brdfgen: error: {}; see brdfgen --help\n", e.what());
    return 2;
  }
  try {
    return run();
  } catch (const brdfgen::UserError& e) {
    std::fflush(stdout);
    fmt::print(stderr, "brdfgen: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "brdfgen: internal error: {}\n", e.what());
    return 2;  // an error; 3 means nothing ran (every run skipped)
  }
}
