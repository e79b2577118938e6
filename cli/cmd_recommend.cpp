// `brdfgen recommend (--scene FILE | --preset P) --budget SPEC ...`: the cheapest variant whose
// model error stays within the budget on the scene's domain and that the device computes
// without NaN/inf there, and its scene-specialized include (conformance/recommend/,
// docs/recommend.md).
#include <fmt/core.h>

#include <memory>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "conformance/backends/vulkan_backend.h"
#include "conformance/recommend/recommend.h"
#include "conformance/recommend/report.h"
#include "conformance/vectors/vectors.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "gen/io.h"
#include "gen/scene.h"
#include "gen/specialize.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::cli {
namespace {

struct RecommendOptions {
  std::string scene, preset, lang, precision, search = "axes", rank = "static", json, emit, device;
  std::vector<std::string> budget, keep, categories;
  uint64_t vectors = recommend::RecommendRequest{}.vectors, seed = 1;
  int rounds = recommend::RecommendRequest{}.rounds;
};

std::string commandLine(const RecommendOptions& o) {
  std::string c = "brdfgen recommend";
  if (!o.scene.empty()) c += " --scene " + o.scene;
  if (!o.preset.empty()) c += " --preset " + o.preset;
  for (const auto& b : o.budget) c += " --budget " + b;
  for (const auto& k : o.keep) c += " --keep " + k;
  for (const auto& k : o.categories) c += " --category " + k;
  if (!o.lang.empty()) c += " --lang " + o.lang;
  if (!o.precision.empty()) c += " --precision " + o.precision;
  c += fmt::format(" --search {} --rank {} --vectors {} --seed {} --rounds {}", o.search, o.rank, o.vectors, o.seed,
                   o.rounds);
  if (!o.device.empty()) c += " --device " + o.device;
  return c;
}

// The manifest's path beside the include: FILE.manifest.json.
std::string manifestPath(const std::string& include) { return include + ".manifest.json"; }

int runRecommend(const RecommendOptions& o) {
  // Everything that needs no device first: a bad input is exit 2 before any device work.
  if (o.scene.empty() == o.preset.empty())
    throw UserError("recommend needs exactly one of --scene FILE (docs/scenes.md) or --preset P (brdfgen list)");
  recommend::RecommendRequest req;
  for (const auto& b : o.budget) req.budget.bounds.push_back(recommend::parseBound(b));
  req.keep = o.keep;
  if (!o.scene.empty()) {
    req.scene = loadScene(o.scene);
    req.lang = req.scene->lang;
    req.precision = req.scene->precision;
  } else {
    req.preset = std::string(findPreset(o.preset).name);
  }
  if (!o.lang.empty()) req.lang = parseLanguage(o.lang);
  if (!o.precision.empty()) req.precision = parsePrecision(o.precision);
  if (o.search != "axes" && o.search != "presets")
    throw UserError("unknown --search '" + o.search + "'; searches are: axes (default), presets");
  req.search = o.search == "presets" ? recommend::Search::presets : recommend::Search::axes;
  if (o.rank != "static" && o.rank != "device")
    throw UserError("unknown --rank '" + o.rank + "'; rankings are: static (default), device");
  req.rank = o.rank == "device" ? recommend::RankBy::device : recommend::RankBy::staticCost;
  if (req.rank == recommend::RankBy::device && o.rounds < 1)
    throw UserError("--rank device needs timing rounds; give --rounds 1 or more");
  if (!o.categories.empty()) {
    req.stiff.emplace();
    for (const auto& c : o.categories)
      if (c != "none") req.stiff->push_back(vectors::categoryIndex(c));
  }
  req.vectors = o.vectors;
  req.seed = o.seed;
  req.rounds = o.rounds;
  recommend::validate(req);
  if (!o.json.empty()) requireOutputFile(o.json);
  if (!o.emit.empty()) {
    requireOutputFile(o.emit);
    if (req.scene) requireOutputFile(manifestPath(o.emit));
  }

  const CompilerWarmUp warmUp({req.lang});  // glslang's tables built while the device opens
  auto backend = backends::openVulkan(o.device);
  std::unique_ptr<Progress> bar;
  std::string phase;
  const auto result = recommend::recommend(req, *backend, [&](const std::string& p, uint64_t done, uint64_t total) {
    if (p != phase) {
      bar.reset();
      bar = std::make_unique<Progress>(p);
      phase = p;
    }
    bar->update(done, total);
  });
  bar.reset();
  fmt::print("{}", recommend::formatReport(result));

  // The include, its manifest and the JSON are one set: all of them or none (gen/io.h).
  OutputSet files;
  if (!o.emit.empty() && result.winner) {
    const VariantKey& key = result.candidates[*result.winner].key;
    if (req.scene) {
      Scene s = *req.scene;
      s.key = key;
      s.presetName = result.candidates[*result.winner].label;
      const SceneInclude inc = emitScene(s, req.lang, req.precision, true);
      files.add(o.emit, inc.emitted.text);
      files.add(manifestPath(o.emit), manifestJson(s, inc, o.emit));
    } else {
      files.add(o.emit, emitInclude(key, {req.lang, req.precision, result.candidates[*result.winner].label}).text);
    }
  }
  if (!o.json.empty()) files.add(o.json, recommend::toJson(result, commandLine(o)));
  files.commit();
  if (!o.emit.empty() && result.winner)
    fmt::print("\nwrote {}{}\n", o.emit, req.scene ? " and " + manifestPath(o.emit) : "");
  return result.winner ? 0 : 1;
}

}  // namespace

void addRecommend(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "recommend", "the cheapest variant within an error budget that is stable for a scene, specialized and emitted");
  auto o = std::make_shared<RecommendOptions>();
  fileOption(cmd->add_option("--scene", o->scene,
                             "the scene file (TOML, docs/scenes.md): its lights and materials are the domain"),
             FileRole::inputFile);
  cmd->add_option("--preset", o->preset, "without a scene: the contract's whole domain, compared with this preset");
  cmd->add_option("--budget", o->budget,
                  "METRIC:BOUND[:LOBE], repeatable, all must hold on the domain's draws: p99-rel, mean-rel, max-abs; "
                  "lobe total (default) or specular")
      ->required();
  cmd->add_option("--keep", o->keep,
                  "a property every candidate must claim, repeatable: non-negative, reciprocal, normalized-d, "
                  "weak-furnace, energy-bounded");
  cmd->add_option("--lang", o->lang, "glsl or hlsl (default: the scene's, else glsl)");
  cmd->add_option("--precision", o->precision, "fp32 or fp16 (default: the scene's, else fp32)");
  cmd->add_option("--search", o->search, "axes (default: coordinate descent from every preset) or presets");
  cmd->add_option("--rank", o->rank, "static (default: SPIR-V instruction cost) or device (its measured time)");
  cmd->add_option("--vectors", o->vectors,
                  "random vectors of the domain; the stiff categories run in full (default: 2000)")
      ->check(wholeNumber(1, 10000000));
  cmd->add_option("--category", o->categories,
                  "stiff categories of the domain, repeatable, or 'none' (default: every in-contract one)");
  cmd->add_option("--seed", o->seed, "seed of the random vectors (default: 1)")->check(wholeNumber(0, kAnyUint64));
  cmd->add_option("--rounds", o->rounds, "timing rounds over the finalists, 0 for none (default: 9)")
      ->check(wholeNumber(0, 100000));
  fileOption(cmd->add_option("--json", o->json,
                             "also write the recommendation, the budget and every candidate as JSON to FILE"),
             FileRole::outputFile);
  fileOption(
      cmd->add_option("--emit", o->emit,
                      "write the winner's include to FILE (scene-specialized, with FILE.manifest.json of what was left "
                      "out)"),
      FileRole::outputFile);
  cmd->add_option("--device", o->device, "Vulkan device name substring or index (see `brdfgen devices`)");
  addTimeout(*cmd);
  cmd->footer(
      "Exit status: 0 a candidate meets the budget; 1 none does (the closest is named with how much it misses); 2 "
      "bad input or error (one line on stderr, nothing written).");
  cmd->callback([&run, o] { run = [o] { return runRecommend(*o); }; });
}

}  // namespace brdfgen::cli
