#include <fmt/core.h>

#include "gen/cli/commands.h"
#include "gen/cli/options.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "gen/io.h"

namespace brdfgen::cli {

void addEmit(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("emit", "write the engine include for a preset or variant");
  auto opts = std::make_shared<VariantOptions>();
  auto out = std::make_shared<std::string>();
  auto dis = std::make_shared<bool>(false);
  auto noCompile = std::make_shared<bool>(false);
  opts->add(*cmd, /*multiple=*/false);
  cmd->add_option("-o,--output", *out, "write the include to FILE (default: stdout)");
  cmd->add_flag("--spirv-dis", *dis, "print the SPIR-V disassembly of the include's check kernel instead");
  cmd->add_flag("--no-compile", *noCompile, "skip the glslang + SPIRV-Tools check of the include");
  cmd->callback([&run, opts, out, dis, noCompile] {
    run = [opts, out, dis, noCompile] {
      const Selected sel = opts->single();
      const Emitted e = emitInclude(sel.key, {sel.lang, sel.precision, sel.presetName});
      // An include that does not compile is never written.
      std::string text = e.text;
      if (!*noCompile || *dis) {
        const auto module = compileInclude(e.text, sel);
        if (*dis) text = disassemble(module);
      }
      if (out->empty())
        fmt::print("{}", text);
      else
        writeFileAtomically(*out, text);
      return 0;
    };
  });
}

}  // namespace brdfgen::cli
