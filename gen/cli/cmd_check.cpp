#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "conformance/backends/select.h"
#include "conformance/check.h"
#include "conformance/check_report.h"
#include "conformance/sweep.h"
#include "gen/cli/commands.h"
#include "gen/cli/options.h"
#include "gen/cli/progress.h"
#include "gen/error.h"
#include "gen/io.h"

namespace brdfgen::cli {

namespace {
struct CheckOptions {
  VariantOptions variants;
  std::string backend = "vulkan", device, include, json;
  std::vector<std::string> categories;
  uint64_t count = 100000, seed = 1;
  size_t failures = 8;
  // --full / --limit: the key space (conformance/sweep.h)
  bool full = false;
  size_t limit = 0;
  std::optional<uint64_t> keySeed;
  unsigned jobs = 1;
  bool countGiven = false;
};

// More random vectors than a check could run in a day on any device.
constexpr uint64_t kMaxVectors = 10'000'000'000ull;

// The default random vectors of one check in a sweep: the stiff categories carry the
// edge cases; a few random ones keep the bulk of the domain in view.
constexpr uint64_t kSweepRandomVectors = 1000;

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

conformance::CheckRequest requestFor(const CheckOptions& o, const Selected& s, conformance::Api api,
                                     const std::string& include) {
  conformance::CheckRequest req;
  req.key = s.key;
  req.label = s.label();
  req.lang = s.lang;
  req.precision = s.precision;
  req.api = api;
  req.includeText = include;
  req.selection = selectionOf(o);
  req.keepFailures = o.failures;
  return req;
}

// One backend: a table per preset x language x precision.
int checkOnOneBackend(const CheckOptions& o, const std::vector<Selected>& selections, const std::string& include) {
  auto backend = backends::openBackend(o.backend, o.device);
  const auto api = conformance::apiOf(o.backend);
  bool allPassed = true;
  nlohmann::json report = nlohmann::json::array();
  for (const auto& s : selections) {
    if (const std::string why = whyCannotRun(o.backend, *backend, s.lang, s.precision); !why.empty()) {
      fmt::print("{} [{}, {}]: skipped: {}\n\n", s.label(), name(s.lang), name(s.precision), why);
      continue;
    }
    Progress bar(fmt::format("{} [{}, {}]", s.label(), name(s.lang), name(s.precision)));
    const auto result = conformance::runCheck(requestFor(o, s, api, include), *backend,
                                              [&](uint64_t d, uint64_t t) { bar.update(d, t); });
    bar.finish();
    fmt::print("{}", conformance::formatCheckTable(result));
    if (!result.passed()) fmt::print("{}", conformance::formatFailures(result));
    fmt::print("\n");
    allPassed = allPassed && result.passed();
    report.push_back(conformance::toJson(result));
  }
  if (!o.json.empty()) writeFileAtomically(o.json, report.dump(2) + "\n");
  return allPassed ? 0 : 1;
}

// --backend all: every path side by side, per preset x precision.
int checkAcrossBackends(const CheckOptions& o, const std::vector<Selected>& selections) {
  struct Path {
    std::string backend;
    Language lang;
    std::string name;
  };
  const std::vector<Path> allPaths = {{"vulkan", Language::glsl, "glsl -> glslang -> vulkan"},
                                      {"vulkan", Language::hlsl, "hlsl -> glslang -> vulkan"},
                                      {"opengl", Language::glsl, "glsl -> GL driver"},
                                      {"cpu", Language::glsl, "cpu reference"}};
  std::map<std::string, std::unique_ptr<backends::Backend>> opened;
  std::map<std::string, std::string> unavailable;
  for (const auto& p : allPaths) {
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
  std::vector<std::pair<Selected, std::string>> seen;
  bool allPassed = true;
  nlohmann::json report = nlohmann::json::array();
  for (const auto& sel : selections) {
    const std::string id = sel.key.str() + std::string(name(sel.precision));
    if (std::any_of(seen.begin(), seen.end(), [&](const auto& x) { return x.second == id; })) continue;
    seen.emplace_back(sel, id);
    std::vector<conformance::CheckRequest> requests;
    std::vector<backends::Backend*> devices;
    std::vector<std::string> names, skipped;
    for (const auto& p : allPaths) {
      Selected s = sel;
      s.lang = p.lang;
      if (unavailable.count(p.backend)) {
        skipped.push_back(p.name + ": " + unavailable[p.backend]);
        continue;
      }
      if (const std::string why = whyCannotRun(p.backend, *opened[p.backend], s.lang, s.precision); !why.empty()) {
        skipped.push_back(p.name + ": " + why);
        continue;
      }
      requests.push_back(requestFor(o, s, conformance::apiOf(p.backend), ""));
      devices.push_back(opened[p.backend].get());
      names.push_back(p.name);
    }
    Progress bar(fmt::format("{} [{}] across paths", sel.label(), name(sel.precision)));
    const auto cross = conformance::runCross(requests, devices, [&](uint64_t d, uint64_t t) { bar.update(d, t); });
    bar.finish();
    fmt::print("{}", conformance::formatCrossTable(
                         fmt::format("{} [{}] across paths\n  variant {}", sel.label(), name(sel.precision), sel.key.str()),
                         cross, names, skipped));
    for (size_t p = 0; p < cross.paths.size(); ++p) {
      if (!cross.paths[p].passed()) fmt::print("  {}:\n{}", names[p], conformance::formatFailures(cross.paths[p]));
      allPassed = allPassed && cross.paths[p].passed();
      nlohmann::json j = conformance::toJson(cross.paths[p]);
      j["path"] = names[p];
      report.push_back(j);
    }
    fmt::print("\n");
  }
  if (!o.json.empty()) writeFileAtomically(o.json, report.dump(2) + "\n");
  return allPassed ? 0 : 1;
}

// --full / --limit N: every (key, target) checked on several threads; the rate and the
// projected time for the whole key space.
int checkKeySpace(const CheckOptions& o) {
  if (!o.variants.presetNames.empty() || !o.variants.variants.empty() || !o.include.empty())
    throw UserError("--full/--limit pick the keys themselves: drop --preset, --variant and --include");
  if (o.backend == "all") throw UserError("--full/--limit run on one backend: use --backend vulkan, opengl or cpu");
  auto backend = backends::openBackend(o.backend, o.device);
  std::string what;
  conformance::SweepRequest req;
  req.keys = keySpace(o.full, o.limit, o.keySeed, what);
  req.api = conformance::apiOf(o.backend);
  req.jobs = o.jobs;
  req.keepFailures = o.failures;
  CheckOptions sel = o;
  if (!o.countGiven) sel.count = kSweepRandomVectors;
  req.selection = selectionOf(sel);
  std::vector<std::string> skipped;
  std::string names;
  for (Language lang : o.variants.languageList())
    for (Precision prec : o.variants.precisionList()) {
      const std::string t = fmt::format("{} {}", name(lang), name(prec));
      if (const std::string why = whyCannotRun(o.backend, *backend, lang, prec); !why.empty()) {
        skipped.push_back(t + ": " + why);
        continue;
      }
      req.targets.push_back({lang, prec});
      names += (names.empty() ? "" : ", ") + t;
    }
  if (req.targets.empty()) throw UserError("no target can run on " + backend->device().name + ": " + skipped[0]);
  const uint64_t perCheck = vectors::VectorStream(req.selection).total();
  fmt::print("check: {} keys ({}; {} valid keys in all) x {} targets ({}) on {}, {} vectors per check\n",
             req.keys.size(), what, countValidKeys(), req.targets.size(), names, backend->device().name, perCheck);
  for (const auto& s : skipped) fmt::print("  skipped {}\n", s);
  std::fflush(stdout);
  Progress bar("check");
  const auto r = conformance::runSweep(req, *backend, [&](size_t d, size_t t) { bar.update(d, t); });
  bar.finish();
  for (const auto& f : r.failures) {
    const std::string target = fmt::format("{} {}", name(f.target.lang), name(f.target.precision));
    if (!f.error.empty()) {
      fmt::print("ERROR {} {}: {}\n", target, f.key.str(), f.error);
      continue;
    }
    std::string cats;
    for (const auto& c : f.result.categories)
      if (c.fail) cats += fmt::format("{}{} ({} of {})", cats.empty() ? "" : ", ", c.category, c.fail, c.vectors);
    fmt::print("FAIL {} {}: {}\n{}", target, f.key.str(), cats, conformance::formatFailures(f.result));
  }
  if (r.failed + r.errors > r.failures.size())
    fmt::print("... and {} more failing checks (--failures N prints more)\n", r.failed + r.errors - r.failures.size());
  const double perMinute = r.checksPerMinute(), keysPerMinute = perMinute / req.targets.size();
  fmt::print("checked {} keys x {} targets = {} checks ({} vectors) on {} threads in {}: {} passed, {} failed, {} "
             "could not run\n",
             req.keys.size(), req.targets.size(), r.checks, r.vectors, r.threads, formatDuration(r.seconds), r.passed,
             r.failed, r.errors);
  fmt::print("rate: {:.0f} checks/min = {:.1f} keys/min with all {} targets\n", perMinute, keysPerMinute,
             req.targets.size());
  if (keysPerMinute > 0)
    fmt::print("projected for the whole key space ({} valid keys x {} targets) at this rate: {}\n", countValidKeys(),
               req.targets.size(), formatDuration(countValidKeys() / keysPerMinute * 60));
  if (!o.json.empty()) {
    nlohmann::json failures = nlohmann::json::array();
    for (const auto& f : r.failures) {
      nlohmann::json j = f.error.empty() ? conformance::toJson(f.result) : nlohmann::json::object();
      j.update({{"key", f.key.str()}, {"lang", name(f.target.lang)}, {"precision", name(f.target.precision)}});
      if (!f.error.empty()) j["error"] = f.error;
      failures.push_back(j);
    }
    const nlohmann::json report = {{"keys", req.keys.size()}, {"targets", req.targets.size()}, {"checks", r.checks},
                                   {"passed", r.passed}, {"failed", r.failed}, {"errors", r.errors},
                                   {"vectors", r.vectors}, {"seconds", r.seconds}, {"threads", r.threads},
                                   {"checks_per_minute", perMinute}, {"valid_keys", countValidKeys()},
                                   {"device", backend->device().name}, {"failures", failures}};
    writeFileAtomically(o.json, report.dump(2) + "\n");
  }
  return r.failed + r.errors == 0 ? 0 : 1;
}

int runChecks(const CheckOptions& o) {
  if (!o.json.empty()) requireOutputFile(o.json);  // before any work
  if (o.full || o.limit > 0) return checkKeySpace(o);
  const auto selections = o.variants.expand();
  if (!o.include.empty() && selections.size() != 1)
    throw UserError("--include checks one include: give one --preset or --variant, one --lang and one --precision");
  if (!o.include.empty() && (o.backend == "all" || o.backend == "cpu"))
    throw UserError("--include runs your include on a device: use --backend vulkan or opengl");
  if (o.backend == "all") return checkAcrossBackends(o, selections);
  return checkOnOneBackend(o, selections, o.include.empty() ? "" : readTextFile(o.include, "include"));
}
}  // namespace

void addCheck(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("check", "run presets or variants on a device against the CPU reference");
  auto o = std::make_shared<CheckOptions>();
  o->variants.add(*cmd, /*multiple=*/true);
  cmd->add_option("--backend", o->backend,
                  "vulkan (default), opengl, cpu (the reference itself: checks the harness), or all (every path "
                  "side by side)");
  cmd->add_option("--device", o->device, "device name substring or index (see `brdfgen devices`)");
  cmd->add_option("--vectors", o->count, "random vectors per run (default: 100000)")->check(wholeNumber(0, kMaxVectors));
  cmd->add_option("--seed", o->seed, "seed of the random vectors (default: 1)")->check(wholeNumber(0, kAnyUint64));
  cmd->add_option("--category", o->categories, "vector categories to run, repeatable (default: all)");
  cmd->add_option("--include", o->include,
                  "check your own include (defining brdf_direct) against --preset/--variant's reference");
  cmd->add_option("--failures", o->failures, "failing vectors to print (default: 8)")->check(wholeNumber(0, 1000000));
  cmd->add_option("--json", o->json, "also write the results as JSON to FILE");
  auto* full = cmd->add_flag("--full", o->full,
                             "check every valid key (stiff categories + 1000 random vectors each unless --vectors); "
                             "prints the rate and the projected time");
  auto* limit = cmd->add_option("--limit", o->limit, "like --full, for the first N valid keys (with --key-seed: N drawn at random)")
                    ->check(wholeNumber(1, 1000000000));
  full->excludes(limit);
  cmd->add_option("--key-seed", o->keySeed, "with --limit: draw the N keys uniformly with this seed")
      ->needs(limit)
      ->check(wholeNumber(0, kAnyUint64));
  cmd->add_option("-j,--jobs", o->jobs, "with --full/--limit: checks run at once (default: 1; each check judges on every hardware thread)")
      ->check(wholeNumber(1, 1024));
  addTimeout(*cmd);
  auto* vectorsOption = cmd->get_option("--vectors");
  cmd->callback([&run, o, vectorsOption] {
    o->countGiven = vectorsOption->count() > 0;
    run = [o] { return runChecks(*o); };
  });
}

}  // namespace brdfgen::cli
