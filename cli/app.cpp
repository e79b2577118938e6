#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"

namespace brdfgen::cli {

void defineCommands(CLI::App& app, Runner& run) {
  forgetFileOptions();
  addEmit(app, run);
  addList(app, run);
  addCheck(app, run);
  addDevices(app, run);
  addVectors(app, run);
  addCompare(app, run);
  addCompile(app, run);
  addGolden(app, run);
  addProperties(app, run);
  addRender(app, run);
  addIdentify(app, run);
  addMerge(app, run);
  addRecommend(app, run);
  app.footer(kExitCodesHelp);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_footer().empty())
      sub->footer(sub->get_name() == "compile" || sub->get_name() == "golden" || sub->get_name() == "compare"
                      ? "Exit status: 0 done and every check passed; 1 a check failed; 2 bad input or error (one "
                        "line on stderr, nothing written)."
                      : "Exit status: 0 done; 2 bad input or error (one line on stderr, nothing written).");
}

}  // namespace brdfgen::cli
