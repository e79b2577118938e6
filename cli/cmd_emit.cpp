#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "conformance/kernel/scene_kernel.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "gen/io.h"
#include "gen/scene.h"
#include "gen/specialize.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace {

struct SceneOptions {
  std::string scene, manifest;
  bool noSpecialize = false;
};

// `emit --scene FILE`: the include specialized to the scene (gen/specialize.h).
int emitForScene(const VariantOptions& opts, const SceneOptions& so, const std::string& out, bool dis, bool noCompile) {
  if (!opts.presetNames.empty() || !opts.variants.empty())
    throw UserError("--scene takes the BRDF from the scene file (its preset or variant); drop --preset and --variant");
  if (!out.empty()) requireOutputFile(out);  // before any work
  if (!so.manifest.empty()) requireOutputFile(so.manifest);
  const Scene scene = loadScene(so.scene);
  const Language lang = opts.langs.empty() ? scene.lang : parseLanguage(opts.langs[0]);
  const Precision precision = opts.precisions.empty() ? scene.precision : parsePrecision(opts.precisions[0]);
  const SceneInclude inc = emitScene(scene, lang, precision, !so.noSpecialize);
  // An include that does not compile is never written: checked inside the scene kernel,
  // which calls brdf_shade.
  std::string text = inc.emitted.text;
  if (!noCompile || dis) {
    const auto kernel = conformance::buildSceneKernel(scene, inc, so.scene + "." + std::string(name(lang)));
    if (dis) text = disassemble(kernel.spirv);
  }
  // The include and its manifest are one set: both are written or neither (gen/io.h).
  OutputSet files;
  if (!out.empty()) files.add(out, text);
  if (!so.manifest.empty()) files.add(so.manifest, manifestJson(scene, inc, out));
  files.commit();
  if (out.empty()) fmt::print("{}", text);
  return 0;
}

}  // namespace

void addEmit(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("emit", "write the engine include for a preset or variant");
  auto opts = std::make_shared<VariantOptions>();
  auto out = std::make_shared<std::string>();
  auto dis = std::make_shared<bool>(false);
  auto noCompile = std::make_shared<bool>(false);
  auto sceneOpts = std::make_shared<SceneOptions>();
  opts->add(*cmd, /*multiple=*/false);
  fileOption(
      cmd->add_option("--scene", sceneOpts->scene,
                      "specialize to a scene file (TOML, docs/scenes.md): brdf_shade over its lights, leaving out what "
                      "the scene never uses"),
      FileRole::inputFile);
  fileOption(cmd->add_option("--manifest", sceneOpts->manifest,
                             "with --scene: write what was left out and why to FILE (JSON)"),
             FileRole::outputFile);
  cmd->add_flag("--no-specialize", sceneOpts->noSpecialize,
                "with --scene: the unspecialized scene include (every light type, every light at run time)");
  fileOption(cmd->add_option("-o,--output", *out, "write the include to FILE (default: stdout)"), FileRole::outputFile);
  cmd->add_flag("--spirv-dis", *dis, "print the SPIR-V disassembly of the include's check kernel instead");
  cmd->add_flag("--no-compile", *noCompile, "skip the glslang + SPIRV-Tools check of the include");
  cmd->callback([&run, opts, out, dis, noCompile, sceneOpts] {
    run = [opts, out, dis, noCompile, sceneOpts] {
      if (!sceneOpts->scene.empty()) return emitForScene(*opts, *sceneOpts, *out, *dis, *noCompile);
      if (!sceneOpts->manifest.empty() || sceneOpts->noSpecialize)
        throw UserError("--manifest and --no-specialize go with --scene FILE");
      if (!out->empty()) requireOutputFile(*out);  // before any work
      const VariantUnderTest sel = opts->single();
      const Emitted e = emitInclude(sel.key, {sel.lang, sel.precision, opts->presetNames.empty() ? "" : sel.label});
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
