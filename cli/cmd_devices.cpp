#include <fmt/core.h>

#include "cli/commands.h"
#include "conformance/backends/select.h"

namespace brdfgen::cli {

void addDevices(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("devices", "list the devices of every backend (pick one with --device)");
  cmd->callback([&run] {
    run = [] {
      bool any = false;
      for (const auto& listing : backends::listAllDevices()) {
        if (!listing.unavailable.empty()) {
          fmt::print("{}: unavailable: {}\n", listing.backend, listing.unavailable);
          continue;
        }
        for (const auto& d : listing.devices) {
          any = true;
          fmt::print("{} {}: {} [{}] driver {} ({}), API {}{}{}\n", d.backend, d.index, d.name, d.type, d.driver,
                     d.driverInfo, d.apiVersion, d.shaderFloat16 ? ", fp16" : "",
                     d.esContext.empty() ? "" : ", GLSL ES on " + d.esContext);
        }
      }
      return any ? 0 : 2;
    };
  });
}

}  // namespace brdfgen::cli
