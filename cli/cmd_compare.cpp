// `brdfgen compare`: variants side by side — implementation error, model error against the
// ground truth, run time and static cost — as a terminal table and report.md / .json /
// .csv / error-vs-time.svg in --out. See docs/compare.md.
#include <fmt/core.h>

#include <unistd.h>

#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "conformance/backends/vulkan_backend.h"
#include "conformance/compare/compare.h"
#include "conformance/compare/report.h"
#include "conformance/kernel/scene_kernel.h"
#include "conformance/render/compare_pictures.h"
#include "gen/compiler.h"
#include "gen/io.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> presets, variants, categories;
  std::string variantsFile, lang = "glsl", precision = "fp32", out = "out/compare", device, baseline, clock = "auto";
  bool all = false;
  uint64_t vectors = compare::CompareRequest{}.selection.randomCount, seed = 1;
  int rounds = compare::CompareRequest{}.rounds, repeats = compare::CompareRequest{}.repeats;
  double dispatchMs = compare::CompareRequest{}.targetDispatchMs;
};

std::vector<compare::Variant> selection(const CompareOptions& o) {
  if (o.all && (!o.presets.empty() || !o.variants.empty() || !o.variantsFile.empty()))
    throw UserError("--all already compares every preset; drop --preset, --variant and --variants");
  if (o.all) return compare::presetVariants();
  std::vector<compare::Variant> out;
  for (const auto& p : o.presets) {
    if (p == "all") {
      for (auto& v : compare::presetVariants()) out.push_back(std::move(v));
      continue;
    }
    const Preset& preset = findPreset(p);
    out.push_back({std::string(preset.name), presetKey(preset.name), true, std::string(preset.description)});
  }
  for (const auto& k : o.variants) {
    VariantKey key = VariantKey::parse(k);
    requireValid(key);
    out.push_back(compare::variantOf(key, ""));
  }
  if (!o.variantsFile.empty())
    for (auto& v : compare::readVariantsFile(o.variantsFile)) out.push_back(std::move(v));
  if (out.empty()) out = compare::presetVariants();  // default: every preset
  return compare::uniqueVariants(std::move(out));
}

// The options as a command line, for the report (every number reproducible from it).
std::string commandLine(const CompareOptions& o) {
  std::string c = "brdfgen compare";
  for (const auto& p : o.presets) c += " --preset " + p;
  for (const auto& v : o.variants) c += " --variant " + v;
  if (!o.variantsFile.empty()) c += " --variants " + o.variantsFile;
  if (o.all) c += " --all";
  c += fmt::format(" --lang {} --precision {} --vectors {} --seed {} --rounds {} --repeats {}", o.lang, o.precision,
                   o.vectors, o.seed, o.rounds, o.repeats);
  for (const auto& cat : o.categories) c += " --category " + cat;
  if (!o.baseline.empty()) c += " --baseline " + o.baseline;
  if (!o.device.empty()) c += " --device " + o.device;
  if (o.clock != "auto") c += " --clock " + o.clock;
  return c;
}

// Fails now, before a long run, when --out could not be created or written later; creates
// nothing (the directory is made once everything is rendered).
void checkOutputDirectory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  while (!p.empty() && !fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  if (!fs::is_directory(p, ec))
    throw UserError("cannot write reports to " + dir + ": " + p.string() + " is not a directory; choose another --out");
  if (::access(p.c_str(), W_OK) != 0)
    throw UserError("cannot write reports to " + dir + ": " + p.string() + " is not writable; choose another --out");
}

// One bar per phase of the run.
class PhaseProgress {
 public:
  void operator()(const std::string& phase, uint64_t done, uint64_t total) {
    if (phase != phase_) {
      bar_.reset();
      bar_ = std::make_unique<Progress>(phase);
      phase_ = phase;
    }
    bar_->update(done, total);
  }
  void finish() { bar_.reset(); }

 private:
  std::string phase_;
  std::unique_ptr<Progress> bar_;
};

}  // namespace

void addCompare(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "compare", "compare variants: implementation error, model error vs a ground truth, run time, static cost");
  auto o = std::make_shared<CompareOptions>();
  cmd->add_option("--preset", o->presets, "preset to compare, repeatable, or 'all' (default: every preset)");
  cmd->add_option("--variant", o->variants, "variant key to compare, repeatable (see `brdfgen list`)");
  fileOption(
      cmd->add_option("--variants", o->variantsFile, "file with one preset name or variant key per line (# comments)"),
      FileRole::inputFile);
  cmd->add_flag("--all", o->all, "compare every preset (also the default when nothing is selected)");
  cmd->add_option("--lang", o->lang, "glsl (default) or hlsl");
  cmd->add_option("--precision", o->precision, "fp32 (default) or fp16");
  fileOption(cmd->add_option("--out", o->out,
                             "directory for report.md/.json/.csv and error-vs-time.svg (default: out/compare)"),
             FileRole::outputDir);
  cmd->add_option("--vectors", o->vectors, "random vectors for the error measurements (default: 20000)")
      ->check(wholeNumber(1, 1000000000));
  cmd->add_option("--seed", o->seed, "seed of the random vectors (default: 1)")->check(wholeNumber(0, kAnyUint64));
  cmd->add_option("--category", o->categories, "vector categories, repeatable (default: all)");
  cmd->add_option("--device", o->device, "Vulkan device name substring or index (see `brdfgen devices`)");
  cmd->add_option("--baseline", o->baseline, "variant or preset the run times are relative to (default: the first)");
  cmd->add_option("--rounds", o->rounds, "timing rounds, variants interleaved (default: 21)")
      ->check(wholeNumber(1, 100000));
  cmd->add_option("--repeats", o->repeats, "timed dispatches per variant per round (default: 3)")
      ->check(wholeNumber(1, 100000));
  addTimeout(*cmd);
  cmd->add_option("--clock", o->clock,
                  "rank run times by 'device' timestamps or, on a CPU device, the process's 'cpu' time (default "
                  "'auto': cpu on a CPU device, device elsewhere)");
  cmd->add_option("--dispatch-ms", o->dispatchMs,
                  "size dispatches so the baseline takes about this many ms (default: 10)")
      ->check(realNumber(0, 60000, /*openLow=*/true));
  // --scene FILE: the scene's unspecialized and specialized includes side by side (docs/scenes.md).
  auto scene = std::make_shared<std::string>();
  fileOption(
      cmd->add_option("--scene", *scene, "compare a scene's unspecialized and specialized include (docs/scenes.md)"),
      FileRole::inputFile);
  cmd->callback([&run, o, scene] {
    run = [o, scene] {
      if (!scene->empty()) {
        const Scene s = loadScene(*scene);
        const CompilerWarmUp warmUp({parseLanguage(o->lang)});  // glslang's tables built while the device opens
        auto backend = backends::openVulkan(o->device);
        const auto c = conformance::compareScene(*backend, s, parseLanguage(o->lang), parsePrecision(o->precision),
                                                 o->vectors, o->seed);
        fmt::print("{}", conformance::formatSceneComparison(c));
        // Both includes are judged against the model: a failing vector is a failed check, as in
        // `check`, whatever the timing says.
        if (c.genericFail + c.specializedFail == 0) return 0;
        fmt::print("FAIL: {} of {} vectors fail on the unspecialized include, {} on the specialized one\n",
                   c.genericFail, c.vectors, c.specializedFail);
        return 1;
      }
      compare::CompareRequest req;
      req.variants = selection(*o);
      req.baseline = o->baseline;
      req.lang = parseLanguage(o->lang);
      req.precision = parsePrecision(o->precision);
      req.selection.randomCount = o->vectors;
      req.selection.seed = o->seed;
      if (!o->categories.empty()) {
        req.selection.categories.clear();
        for (const auto& c : o->categories) req.selection.categories.push_back(vectors::categoryIndex(c));
      }
      if (o->rounds < 1 || o->repeats < 1 || !(o->dispatchMs > 0))
        throw UserError("--rounds, --repeats and --dispatch-ms must be positive");
      req.rounds = o->rounds;
      req.repeats = o->repeats;
      req.targetDispatchMs = o->dispatchMs;
      if (o->clock != "auto" && o->clock != "device" && o->clock != "cpu")
        throw UserError("unknown --clock '" + o->clock + "'; clocks are: auto, device, cpu");
      req.clock = o->clock == "cpu"      ? compare::RankClock::cpu
                  : o->clock == "device" ? compare::RankClock::device
                                         : compare::RankClock::automatic;
      checkOutputDirectory(o->out);
      const CompilerWarmUp warmUp({req.lang});  // glslang's tables built while the device opens
      auto backend = backends::openVulkan(o->device);
      PhaseProgress progress;
      const auto result = compare::runCompare(req, *backend, std::ref(progress));
      progress.finish();
      fmt::print("{}", compare::formatTable(result));
      // The reports, and the sphere grids and difference maps beside report.md and linked from it
      // (docs/pictures.md), are one set: all renamed into place once every one is complete.
      OutputSet files;
      const std::string pictures = render::addComparePictures(result, *backend, o->out, files);
      compare::addReports(result, o->out, commandLine(*o), pictures, files);
      ensureDirectory(o->out);
      files.commit();
      fmt::print(
          "\nwrote {0}/report.md, {0}/report.json, {0}/report.csv, {0}/error-vs-time.svg, and the sphere "
          "grids and difference maps (spheres-*.png, diff-*.png)\n",
          o->out);
      // The implementation check of each variant is a check: a failing vector is exit 1.
      std::string failing;
      for (const auto& v : result.variants)
        if (v.implementation && v.implementation->total.fail)
          failing += fmt::format("{}{} ({} vectors)", failing.empty() ? "" : ", ", v.variant.label,
                                 v.implementation->total.fail);
      if (failing.empty()) return 0;
      fmt::print("FAIL: the implementation check fails for {}\n", failing);
      return 1;
    };
  });
}

}  // namespace brdfgen::cli
