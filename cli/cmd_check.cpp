#include <fmt/core.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/check_options.h"
#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "cli/pipeline_cache.h"
#include "cli/progress.h"
#include "cli/shard.h"
#include "conformance/backends/select.h"
#include "conformance/check/check.h"
#include "conformance/check/explain.h"
#include "conformance/check/sweep.h"
#include "conformance/judge/judge_lanes.h"
#include "conformance/report/check_report.h"
#include "conformance/report/junit.h"
#include "conformance/report/key_space.h"
#include "gen/compiler.h"
#include "gen/io.h"
#include "model/error.h"

namespace brdfgen::cli {

vectors::Selection selectionOf(const CheckOptions& o) {
  vectors::Selection sel = vectors::defaultSelection();
  sel.randomCount = o.count;
  sel.seed = o.seed;
  if (!o.categories.empty()) {
    sel.categories.clear();
    for (const auto& c : o.categories) sel.categories.push_back(vectors::categoryIndex(c));
  }
  return sel;
}

namespace {
// More random vectors than a check could run in a day on any device.
constexpr uint64_t kMaxVectors = 10'000'000'000ull;

// --stage: unknown names are bad input.
std::vector<Stage> stagesOf(const CheckOptions& o) {
  if (o.stage == "compute") return {Stage::compute};
  if (o.stage == "fragment") return {Stage::fragment};
  if (o.stage == "all") return {Stage::compute, Stage::fragment};
  throw UserError("unknown stage '" + o.stage + "'; --stage takes compute, fragment or all");
}

conformance::CheckRequest requestFor(const CheckOptions& o, const VariantUnderTest& s, conformance::Api api,
                                     const std::string& include, Stage stage = Stage::compute) {
  conformance::CheckRequest req;
  req.stage = stage;
  req.key = s.key;
  req.label = s.label;
  req.lang = s.lang;
  req.precision = s.precision;
  req.api = api;
  req.includeText = include;
  if (!include.empty()) req.includeOrigin = o.include.origin();
  req.selection = selectionOf(o);
  req.keepFailures = o.failures;
  req.strictDomain = o.strictDomain;
  req.fullJudge = o.fullJudge;
  req.requireStable = o.requireStable;
  req.workflowInputs = o.inputs == "workflow";
  req.equivalentSpellings = !include.empty() && !o.ownSpelling;
  return req;
}

// Include mode is stricter than driver mode: the preset's own include runs the same vectors on
// this device first. Where it has no warning, a warning on the user's include is the include's
// doing, so it counts as a failure; where the user's include is unstable on more vectors of a
// category than it, that fails too (--lenient: both stay findings).
void holdToOwnInclude(const CheckOptions& o, const VariantUnderTest& s, conformance::Api api,
                      backends::Backend& backend, Stage stage, conformance::CheckRequest& req) {
  conformance::CheckRequest own = requestFor(o, s, api, "", stage);
  Progress bar(fmt::format("{} [{}, {}] (the preset's own include first)", s.label, name(s.lang), name(s.precision)));
  const auto r = conformance::runCheck(own, backend, [&](uint64_t d, uint64_t t) { bar.update(d, t); });
  bar.finish();
  conformance::holdToOwnInclude(req, r, o.lenient);
  if (o.lenient) {
    fmt::print(
        "include mode: --lenient: warnings on your include stay warnings, and more NaN/inf than {}'s own include "
        "is a finding\n",
        s.label);
    return;
  }
  if (req.warnIsFail) {
    fmt::print(
        "include mode: {}'s own include runs these vectors on this device with no warning, so a warning on "
        "your include counts as a failure (--lenient: warnings pass)\n",
        s.label);
    return;
  }
  fmt::print(
      "include mode: {}'s own include has {} warnings and {} failures on this device: warnings on your include "
      "stay warnings\n",
      s.label, r.total.warn, r.total.fail);
}

// --stage all: compute and fragment over one vector stream, side by side, with how far
// apart the two stages land on the same vectors.
bool checkStages(const CheckOptions& o, const VariantUnderTest& s, backends::Backend& backend,
                 const std::string& include, nlohmann::json& report) {
  const auto api = conformance::apiOf(o.backend);
  const std::vector<conformance::CheckRequest> requests = {requestFor(o, s, api, include, Stage::compute),
                                                           requestFor(o, s, api, include, Stage::fragment)};
  const std::vector<std::string> names = {"compute shader", "fragment shader"};
  Progress bar(fmt::format("{} [{}, {}] compute vs fragment", s.label, name(s.lang), name(s.precision)));
  const auto cross =
      conformance::runCross(requests, {&backend, &backend}, [&](uint64_t d, uint64_t t) { bar.update(d, t); });
  bar.finish();
  fmt::print("{}", conformance::formatCrossTable(fmt::format("{} [{}, {}] compute vs fragment stage\n  variant {}",
                                                             s.label, name(s.lang), name(s.precision), s.key.str()),
                                                 cross, names, {}));
  const double apart = cross.maxDisagreementUlps.back().second;
  if (apart > 0) {
    std::string where;
    for (const auto& [category, ulps] : cross.maxDisagreementUlps)
      if (ulps > 0 && category != "all")
        where += fmt::format("{}{} ({:.1f} ulp)", where.empty() ? "" : ", ", category, ulps);
    fmt::print("  the stages disagree in: {} (each stage is judged against the reference above)\n", where);
  } else {
    fmt::print("  the stages agree bit for bit on every vector\n");
  }
  bool passed = true;
  for (size_t p = 0; p < cross.paths.size(); ++p) {
    if (!cross.paths[p].passed()) fmt::print("  {}:\n{}", names[p], conformance::formatFailures(cross.paths[p]));
    passed = passed && cross.paths[p].passed();
    nlohmann::json j = conformance::toJson(cross.paths[p]);
    j["stage"] = p == 0 ? "compute" : "fragment";
    report.push_back(j);
  }
  fmt::print("\n");
  return passed;
}

// One backend's selections (check's default runs WGSL's on a second backend, Dawn).
struct BackendRun {
  std::string backend;
  std::vector<VariantUnderTest> selections;
};

// A table per preset x language x precision, on each run's backend in turn; one report, one
// JUnit file, one exit status for all of them.
int checkOnBackends(const CheckOptions& options, const std::vector<BackendRun>& runs, const std::string& include) {
  bool allPassed = true;
  nlohmann::json report = nlohmann::json::array();
  conformance::junit::Report junit("check");
  std::vector<std::string> skipped;
  // glslang's tables for the kernels' languages are built while the first device opens.
  std::vector<Language> languages;
  for (const BackendRun& run : runs)
    for (const auto& s : run.selections) languages.push_back(s.lang);
  const CompilerWarmUp warmUp(languages);
  for (const BackendRun& run : runs) {
    CheckOptions o = options;
    o.backend = run.backend;
    const std::vector<Stage> stages = stagesOf(o);
    const bool glslEsOnly = std::all_of(run.selections.begin(), run.selections.end(),
                                        [](const VariantUnderTest& s) { return s.lang == Language::glsl_es; });
    if (o.backend != "vulkan" && stages.back() == Stage::fragment && !(o.backend == "opengl" && glslEsOnly))
      throw UserError("--stage " + o.stage +
                      " runs on the vulkan backend (GLSL ES's also on opengl); use --backend vulkan or --stage "
                      "compute");
    std::unique_ptr<backends::Backend> backend;
    const auto openStart = std::chrono::steady_clock::now();
    try {
      backend = backends::openBackend(o.backend, o.device);
    } catch (const UserError& e) {
      if (options.backendGiven || &run == &runs.front()) throw;
      // The default's second backend (Dawn for WGSL) is a skip, not an error, where it cannot open.
      for (const auto& s : run.selections)
        skipped.push_back(
            fmt::format("{} [{}, {}] on {}: {}", s.label, name(s.lang), name(s.precision), o.backend, e.what()));
      fmt::print("{} runs skipped on {}: {}\n\n", run.selections.size(), o.backend, e.what());
      continue;
    }
    if (o.timing)  // a cost of the command, outside every check's own wall below
      fmt::print("timing: {} opened in {:.3f} s (once, before its checks)\n\n", o.backend,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - openStart).count());
    const auto api = conformance::apiOf(o.backend);
    for (const auto& s : run.selections) {
      if (const std::string why = whyCannotRun(o.backend, *backend, s.lang, s.precision); !why.empty()) {
        fmt::print("{} [{}, {}]: skipped: {}\n\n", s.label, name(s.lang), name(s.precision), why);
        junit.addSkippedCheck(s, o.backend, selectionOf(o), why);
        skipped.push_back(
            fmt::format("{} [{}, {}] on {}: {}", s.label, name(s.lang), name(s.precision), o.backend, why));
        continue;
      }
      if (stages.size() > 1) {
        allPassed = checkStages(o, s, *backend, include, report) && allPassed;
        continue;
      }
      conformance::CheckRequest req = requestFor(o, s, api, include, stages[0]);
      if (!include.empty()) holdToOwnInclude(o, s, api, *backend, stages[0], req);
      const std::string stageNote = stages[0] == Stage::compute ? "" : ", fragment stage";
      Progress bar(fmt::format("{} [{}, {}{}]", s.label, name(s.lang), name(s.precision), stageNote));
      const auto result = conformance::runCheck(req, *backend, [&](uint64_t d, uint64_t t) { bar.update(d, t); });
      bar.finish();
      const auto reportStart = std::chrono::steady_clock::now();
      if (stages[0] != Stage::compute)
        fmt::print("stage: {} (graphics pipeline, one vector per pixel)\n", conformance::name(stages[0]));
      fmt::print("{}", conformance::formatCheckTable(result));
      if (!result.passed()) {
        fmt::print("{}", conformance::formatFailures(result));
        fmt::print("{}", conformance::formatExplanation(
                             conformance::explainFailures(result, resolvedFor(s.key, s.precision), s.precision)));
      }
      if (o.timing) {
        const double report = std::chrono::duration<double>(std::chrono::steady_clock::now() - reportStart).count();
        // how the judge ran: judge_lanes.h's width (BRDFGEN_LANES caps it)
        const int lanes = conformance::judge_lanes::lanes();
        const std::string how = lanes == 8   ? "8 lanes (AVX-512)"
                                : lanes == 4 ? "4 lanes (AVX2)"
                                             : "one vector at a time";
        // the filter's share: vectors decided without their interval
        const uint64_t certified = result.total.certified + result.stressTotal.certified;
        const uint64_t all = result.total.vectors + result.stressTotal.vectors;
        const std::string filter =
            o.fullJudge ? "filter off (--full-judge)"
            : lanes == 0
                ? "filter off (no lanes)"
                : fmt::format("filter {:.1f} % ({} of {} vectors decided without their interval{})",
                              all ? 100.0 * static_cast<double>(certified) / static_cast<double>(all) : 0.0, certified,
                              all, result.filterTurnedOff ? "; then turned off: it decided too few to pay" : "");
        // the wall in two: the setup (kernel and pipeline, a fixed cost) and the vectors' part,
        // which the overlapped stages should bring near the device's own time
        const double vectorsWall = result.wallSeconds - result.setupSeconds;
        fmt::print(
            "  timing: generation {:.3f} s, device {:.3f} s, judge {:.3f} s ({:.3f} s CPU, {:.1f}x the device, {}), "
            "report {:.3f} s; wall {:.3f} s (setup {:.3f} s: the include compiled and loaded; the vectors {:.3f} s{}); "
            "{}\n",
            result.generationSeconds, result.deviceSeconds, result.judgeSeconds, result.judgeCpuSeconds,
            result.deviceSeconds > 0 ? result.judgeCpuSeconds / result.deviceSeconds : 0.0, how, report,
            result.wallSeconds + report, result.setupSeconds, vectorsWall,
            result.deviceSeconds > 0 ? fmt::format(", {:.1f}x the device", vectorsWall / result.deviceSeconds) : "",
            filter);
      }
      fmt::print("\n");
      allPassed = allPassed && result.passed();
      nlohmann::json j = conformance::toJson(result);
      j["stage"] = conformance::name(stages[0]);
      report.push_back(j);
      junit.addCheck(result, o.backend);
    }
  }
  if (report.empty()) return nothingRan(skipped, options.allowSkip);
  if (!options.json.empty()) writeFileAtomically(options.json, report.dump(2) + "\n");
  if (!options.junit.empty()) junit.write(options.junit);
  return allPassed ? 0 : 1;
}

// --backend all: every path side by side, per preset x precision.
int checkAcrossBackends(const CheckOptions& o, const std::vector<VariantUnderTest>& selections) {
  struct Path {
    std::string backend;
    Language lang;
    std::string name;
    Stage stage = Stage::compute;
  };
  const std::vector<Path> allPaths = {{"vulkan", Language::glsl, "glsl -> glslang -> vulkan"},
                                      {"vulkan", Language::hlsl, "hlsl -> glslang -> vulkan"},
                                      {"vulkan", Language::glsl, "glsl -> vulkan fragment", Stage::fragment},
                                      {"vulkan", Language::hlsl, "hlsl -> vulkan fragment", Stage::fragment},
                                      {"opengl", Language::glsl, "glsl -> GL driver"},
                                      {"cpu", Language::glsl, "cpu reference"},
                                      {"opengl", Language::glsl_es, "glsl-es -> GL ES 3.2 context"},
                                      {"opengl", Language::glsl_es, "glsl-es -> GL ES fragment", Stage::fragment},
                                      {"naga", Language::wgsl, "wgsl -> naga -> vulkan"},
                                      {"dawn", Language::wgsl, "wgsl -> dawn"}};
  // Each language's paths when the selections have it (GLSL's and HLSL's together).
  const bool wgsl = std::any_of(selections.begin(), selections.end(),
                                [](const VariantUnderTest& s) { return s.lang == Language::wgsl; });
  const bool glslEs = std::any_of(selections.begin(), selections.end(),
                                  [](const VariantUnderTest& s) { return s.lang == Language::glsl_es; });
  const bool others = std::any_of(selections.begin(), selections.end(), [](const VariantUnderTest& s) {
    return s.lang == Language::glsl || s.lang == Language::hlsl;
  });
  std::vector<Path> paths;
  for (const Path& p : allPaths)
    if ((p.lang == Language::wgsl ? wgsl : p.lang == Language::glsl_es ? glslEs : others) || p.backend == "cpu")
      paths.push_back(p);
  const CompilerWarmUp warmUp(languagesOf(selections));  // glslang's tables built while the devices open
  std::map<std::string, std::unique_ptr<backends::Backend>> opened;
  std::map<std::string, std::string> unavailable;
  for (const auto& p : paths) {
    if (opened.count(p.backend) || unavailable.count(p.backend)) continue;
    try {
      opened[p.backend] = backends::openBackend(p.backend, p.backend == "cpu" ? "" : o.device);
    } catch (const UserError& e) {
      unavailable[p.backend] = e.what();
    }
  }
  if (opened.size() <= 1 && opened.count("cpu"))
    throw UserError("no device backend is available (" + unavailable["vulkan"] + ")");
  // One table per key x precision; the language of a selection is replaced by the paths'.
  std::vector<std::pair<VariantUnderTest, std::string>> seen;
  std::vector<std::string> allSkipped;
  bool allPassed = true;
  nlohmann::json report = nlohmann::json::array();
  conformance::junit::Report junit("check");
  for (const auto& sel : selections) {
    const std::string id = sel.key.str() + std::string(name(sel.precision));
    if (std::any_of(seen.begin(), seen.end(), [&](const auto& x) { return x.second == id; })) continue;
    seen.emplace_back(sel, id);
    std::vector<conformance::CheckRequest> requests;
    std::vector<backends::Backend*> devices;
    std::vector<std::string> names, skipped;
    for (const auto& p : paths) {
      VariantUnderTest s = sel;
      s.lang = p.lang;
      std::string why = unavailable.count(p.backend) ? unavailable[p.backend]
                                                     : whyCannotRun(p.backend, *opened[p.backend], s.lang, s.precision);
      if (!why.empty()) {
        skipped.push_back(p.name + ": " + why);
        junit.addSkippedCheck(s, p.backend, selectionOf(o), why);
        allSkipped.push_back(fmt::format("{} [{}] {}", sel.label, name(sel.precision), skipped.back()));
        continue;
      }
      requests.push_back(requestFor(o, s, conformance::apiOf(p.backend), "", p.stage));
      devices.push_back(opened[p.backend].get());
      names.push_back(p.name);
    }
    Progress bar(fmt::format("{} [{}] across paths", sel.label, name(sel.precision)));
    const auto cross = conformance::runCross(requests, devices, [&](uint64_t d, uint64_t t) { bar.update(d, t); });
    bar.finish();
    fmt::print("{}", conformance::formatCrossTable(fmt::format("{} [{}] across paths\n  variant {}", sel.label,
                                                               name(sel.precision), sel.key.str()),
                                                   cross, names, skipped));
    for (size_t p = 0; p < cross.paths.size(); ++p) {
      if (!cross.paths[p].passed()) fmt::print("  {}:\n{}", names[p], conformance::formatFailures(cross.paths[p]));
      allPassed = allPassed && cross.paths[p].passed();
      nlohmann::json j = conformance::toJson(cross.paths[p]);
      j["path"] = names[p];
      j["stage"] = conformance::name(requests[p].stage);
      report.push_back(j);
      junit.addCheck(cross.paths[p], cross.paths[p].device.backend);
    }
    fmt::print("\n");
  }
  if (report.empty()) return nothingRan(allSkipped, o.allowSkip);
  if (!o.json.empty()) writeFileAtomically(o.json, report.dump(2) + "\n");
  if (!o.junit.empty()) junit.write(o.junit);
  return allPassed ? 0 : 1;
}

int runChecks(const CheckOptions& o) {
  const std::vector<Stage> stages = stagesOf(o);  // an unknown stage is bad input before anything runs
  if ((o.full || o.limit > 0) && stages.back() != Stage::compute)
    throw UserError("--full/--limit run the compute stage; drop --stage");
  if (!o.json.empty()) requireOutputFile(o.json);  // before any work
  if (!o.junit.empty()) requireOutputFile(o.junit);
  if (o.full || o.limit > 0) return checkKeySpace(o);
  if (!o.shard.empty()) throw UserError("--shard I/N splits the key space: give it with --full or --limit N");
  if (!o.pipelineCache.empty())
    throw UserError("--pipeline-cache DIR goes with --full or --limit N (other checks use ~/.cache/brdfgen)");
  // Without --lang, every language: WGSL too, on naga (the Vulkan device) and, without
  // --backend, on Dawn as well.
  // (WGSL runs as a compute kernel only: the fragment stage keeps GLSL and HLSL.)
  VariantOptions variants = o.variants;
  if (variants.langs.empty() && stages.back() == Stage::compute) variants.langs = {"glsl", "hlsl", "wgsl"};
  const auto selections = variants.expand();
  if (!o.include.given() && !o.include.dirs.empty())
    throw UserError("-I DIR goes with --include FILE: it is where FILE's own #include files are");
  if (o.include.given() && selections.size() != 1)
    throw UserError("--include checks one include: give one --preset or --variant, one --lang and one --precision");
  if (o.include.given() && (o.backend == "all" || o.backend == "cpu"))
    throw UserError("--include runs your include on a device: use --backend vulkan or opengl");
  if (o.backend == "all") {
    if (o.stage != "compute")
      throw UserError("--backend all already runs the fragment stage as a path of its own; drop --stage");
    return checkAcrossBackends(o, selections);
  }
  std::vector<BackendRun> runs = {{o.backend, selections}};
  if (!o.backendGiven && !o.include.given()) {
    std::vector<VariantUnderTest> wgsl;
    for (const auto& s : selections)
      if (s.lang == Language::wgsl) wgsl.push_back(s);
    if (!wgsl.empty()) runs.push_back({"dawn", wgsl});
  }
  return checkOnBackends(o, runs, o.include.given() ? o.include.load(selections.front()).text : "");
}
}  // namespace

void addCheck(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("check", "run presets or variants on a device against the CPU reference");
  auto o = std::make_shared<CheckOptions>();
  o->variants.add(*cmd, /*multiple=*/true);
  cmd->add_option("--backend", o->backend,
                  "vulkan (default; WGSL through naga), opengl, dawn (WGSL through Tint), naga, cpu (the reference "
                  "itself: checks the harness), or all (every path side by side). Without it, WGSL runs on both "
                  "naga and dawn")
      ->each([o](const std::string&) { o->backendGiven = true; });
  cmd->add_option("--stage", o->stage,
                  "compute (default), fragment (the same vectors through a fragment shader of a graphics pipeline, "
                  "one per pixel; vulkan only) or all (both, and where they disagree)");
  cmd->add_option("--device", o->device, "device name substring or index (see `brdfgen devices`)");
  cmd->add_option("--vectors", o->count, "random vectors per run (default: 100000)")
      ->check(wholeNumber(0, kMaxVectors));
  cmd->add_option("--seed", o->seed, "seed of the random vectors (default: 1)")->check(wholeNumber(0, kAnyUint64));
  cmd->add_option("--category", o->categories, "vector categories to run, repeatable (default: all)");
  o->include.add(*cmd, "check your own include (defining brdf_direct) against --preset/--variant's reference");
  cmd->add_flag("--allow-skip", o->allowSkip,
                "exit 0 when every requested run was skipped (default: exit 3, nothing ran)");
  cmd->add_option("--failures", o->failures, "failing vectors to print (default: 8)")->check(wholeNumber(0, 1000000));
  fileOption(cmd->add_option("--json", o->json, "also write the results as JSON to FILE"), FileRole::outputFile);
  fileOption(cmd->add_option(
                 "--junit", o->junit,
                 "also write the results as JUnit XML to FILE: a testsuite per preset/variant x target, a testcase "
                 "per vector category (per key with --full/--limit)"),
             FileRole::outputFile);
  auto* full = cmd->add_flag("--full", o->full,
                             "check every valid key (stiff categories + 1000 random vectors each unless --vectors); "
                             "prints the rate and the projected time");
  auto* limit = cmd->add_option("--limit", o->limit,
                                "like --full, for the first N valid keys (with --key-seed: N drawn at random)")
                    ->check(wholeNumber(1, 1000000000));
  full->excludes(limit);
  cmd->add_option("--key-seed", o->keySeed, "with --limit: draw the N keys uniformly with this seed")
      ->needs(limit)
      ->check(wholeNumber(0, kAnyUint64));
  cmd->add_option("-j,--jobs", o->jobs,
                  "with --full/--limit: checks run at once (default: 1; each check judges on every hardware thread)")
      ->check(wholeNumber(1, 1024));
  cmd->add_option("--shard", o->shard,
                  "with --full/--limit: check the I-th of N disjoint parts of the keys (every N-th key from the "
                  "I-th, I from 0); --json FILE then records what `brdfgen merge` needs")
      ->type_name("I/N");
  fileOption(cmd->add_option(
                 "--pipeline-cache", o->pipelineCache,
                 "with --full/--limit: keep compiled pipelines in DIR between runs (Mesa's shader cache in DIR/mesa, "
                 "the VkPipelineCache file, written atomically; a corrupt or foreign one is ignored with a note); "
                 "default: a private, empty cache per run"),
             FileRole::outputDir)
      ->type_name("DIR");
  addTimeout(*cmd);
  cmd->add_flag("--timing", o->timing,
                "print where each check's time went: vector generation, device, judge (wall and CPU), report, and "
                "how long the device took to open");
  cmd->add_flag("--full-judge", o->fullJudge,
                "compute every vector's interval: no filter, and the resolution over every vector (default: the "
                "filter decides most vectors without their interval, and the resolution is over the first "
                "131072 vectors of each category and every 16th after them); the verdicts are the same");
  cmd->add_flag("--strict-domain", o->strictDomain,
                "judge stress vectors (outside the contract: non-unit n, v, l; albedo, f0, roughness, metalness "
                "outside [0, 1]) for conformance too, not for robustness only");
  cmd->add_flag("--require-stable", o->requireStable,
                "fail when the device returns NaN/inf on an in-contract vector where the model is finite");
  cmd->add_flag("--lenient", o->lenient,
                "with --include: warnings stay warnings even when the preset's own include has none, and NaN/inf on "
                "more vectors than it is a finding, not a failure");
  cmd->add_flag("--own-spelling", o->ownSpelling,
                "with --include: admit only the key's own spelling, not its equivalent ones (model/equivalence.cpp)");
  cmd->add_option("--inputs", o->inputs,
                  "given (default): f0 is an input; workflow: f0 = mix(0.04, albedo, metalness) in every vector and "
                  "in the model, for includes that derive F0 from the base colour")
      ->check(CLI::IsMember({"given", "workflow"}));
  cmd->footer(kExitCodesHelp);
  auto* vectorsOption = cmd->get_option("--vectors");
  cmd->callback([&run, o, vectorsOption] {
    o->countGiven = vectorsOption->count() > 0;
    run = [o] { return runChecks(*o); };
  });
}

}  // namespace brdfgen::cli
