#include <fmt/core.h>

#include <time.h>

#include <algorithm>
#include <span>

#include "cli/check_options.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "cli/pipeline_cache.h"
#include "cli/progress.h"
#include "cli/shard.h"
#include "conformance/backends/select.h"
#include "conformance/check/sweep.h"
#include "conformance/report/check_report.h"
#include "conformance/report/junit.h"
#include "conformance/report/key_space.h"
#include "gen/compiler.h"
#include "gen/io.h"
#include "model/error.h"

namespace brdfgen::cli {
namespace {

// The cost of a check's pipeline, cold and warm: a sample of the run's checks again, in a
// fresh private cache (cli/pipeline_cache.h), once cold and once after reopening the
// device on the cache that first pass filled. CPU seconds per check, the same vectors as the run.
conformance::PipelineCost measurePipelineCost(const CheckOptions& o, const conformance::SweepRequest& run) {
  conformance::SweepRequest req = run;
  // a twentieth of the run's checks, at least 4 and at most 16 (whole keys, every target)
  const size_t checks = std::clamp<size_t>(run.keys.size() * run.targets.size() / 20, 4, 16);
  const size_t keys = std::min(run.keys.size(), (checks + run.targets.size() - 1) / run.targets.size());
  req.keys.resize(keys);
  req.jobs = 1;
  req.keepFailures = 0;
  PipelineCacheDir scratch("");
  // The process's CPU time, not the wall clock: the JIT and the judge run on this process's
  // threads, and CPU time does not stretch when other processes take the cores, as the
  // wall clock of a loaded machine does between the two passes.
  auto cpuSeconds = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
  };
  auto perCheck = [&](backends::Backend& backend) {
    const double t0 = cpuSeconds();
    const auto r = conformance::runSweep(req, backend);
    return r.checks ? (cpuSeconds() - t0) / double(r.checks) : 0.0;
  };
  conformance::PipelineCost cost;
  {
    auto backend = backends::openBackend(o.backend, o.device);
    cost.cold = perCheck(*backend);
  }  // closing the device lets Mesa finish writing its cache
  auto backend = backends::openBackend(o.backend, o.device);
  cost.warm = perCheck(*backend);
  cost.sample = keys * run.targets.size();
  return cost;
}

}  // namespace

int checkKeySpace(const CheckOptions& o) {
  if (!o.variants.presetNames.empty() || !o.variants.variants.empty() || o.include.given())
    throw UserError("--full/--limit pick the keys themselves: drop --preset, --variant and --include");
  if (o.backend == "all") throw UserError("--full/--limit run on one backend: use --backend vulkan, opengl or cpu");
  const std::optional<Shard> shard = o.shard.empty() ? std::nullopt : std::optional(parseShard(o.shard));
  std::string what;
  const std::vector<VariantKey> selected = keySpace(o.full, o.limit, o.keySeed, what);
  conformance::SweepRequest req;
  req.keys = shard ? shardKeys(selected, *shard) : selected;  // before any device work: bad input first
  PipelineCacheDir cache(o.pipelineCache);                    // before the Vulkan instance exists
  const CompilerWarmUp warmUp(o.variants.languageList());     // glslang's tables built while the device opens
  auto backend = backends::openBackend(o.backend, o.device);
  cache.load(backend->device());
  req.api = conformance::apiOf(o.backend);
  req.jobs = o.jobs;
  // JUnit has a case per key: keep every failing check (only --failures of them are printed).
  req.keepFailures = o.junit.empty() && o.json.empty() ? o.failures : req.keys.size() * 4;
  CheckOptions sel = o;
  if (!o.countGiven) sel.count = kSweepRandomVectors;
  req.selection = selectionOf(sel);
  std::vector<std::string> skipped;
  std::string names;
  conformance::junit::Report junit("check");
  for (Language lang : o.variants.languageList())
    for (Precision prec : o.variants.precisionList()) {
      const std::string t = fmt::format("{} {}", name(lang), name(prec));
      if (const std::string why = whyCannotRun(o.backend, *backend, lang, prec); !why.empty()) {
        skipped.push_back(t + ": " + why);
        junit.addSkippedSweepTarget(req, {lang, prec}, o.backend, why);
        continue;
      }
      req.targets.push_back({lang, prec});
      names += (names.empty() ? "" : ", ") + t;
    }
  if (req.targets.empty()) {
    for (auto& s : skipped) s += " on " + backend->device().name;
    return nothingRan(skipped, o.allowSkip);
  }
  size_t warmBefore = 0;  // checks whose pipelines an earlier run put in --pipeline-cache DIR
  for (const auto& k : req.keys)
    for (const auto& t : req.targets) warmBefore += cache.has(targetName(t), k.str());
  const uint64_t perCheck = vectors::VectorStream(req.selection).total();
  const std::string shardNote =
      shard ? fmt::format("shard {}: {} of {} keys", shard->str(), req.keys.size(), selected.size())
            : fmt::format("{} keys", req.keys.size());
  const size_t validKeys = countValidKeys();
  fmt::print("check: {} ({}; {} valid keys in all) x {} targets ({}) on {}, {} vectors per check\n", shardNote, what,
             validKeys, req.targets.size(), names, backend->device().name, perCheck);
  for (const auto& s : skipped) fmt::print("  skipped {}\n", s);
  std::fflush(stdout);
  Progress bar("check");
  const auto r = conformance::runSweep(req, *backend, [&](size_t d, size_t t) { bar.update(d, t); });
  bar.finish();
  const size_t shown = std::min(r.failures.size(), o.failures);
  for (const auto& f : std::span(r.failures).first(shown)) {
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
  if (r.failed + r.errors > shown)
    fmt::print("... and {} more failing checks (--failures N prints more)\n", r.failed + r.errors - shown);
  const double perMinute = r.checksPerMinute(), keysPerMinute = perMinute / req.targets.size();
  fmt::print(
      "checked {} keys x {} targets = {} checks ({} vectors) on {} threads in {}: {} passed, {} failed, {} "
      "could not run\n",
      req.keys.size(), req.targets.size(), r.checks, r.vectors, r.threads, formatDuration(r.seconds), r.passed,
      r.failed, r.errors);
  fmt::print("rate: {:.0f} checks/min = {:.1f} keys/min with all {} targets\n", perMinute, keysPerMinute,
             req.targets.size());
  if (keysPerMinute > 0)
    fmt::print("projected for the whole key space ({} valid keys x {} targets) at this rate: {}\n", validKeys,
               req.targets.size(), formatDuration(validKeys / keysPerMinute * 60));

  // Cold and warm pipelines (cli/pipeline_cache.h). The run's own checks give its mean
  // time per check; the sample gives what a pipeline costs cold over warm.
  for (size_t i = 0; i < r.results.size(); ++i)
    if (r.results[i].status != conformance::SweepCheck::Status::error)
      cache.add(targetName(req.targets[i % req.targets.size()]), req.keys[i / req.targets.size()].str());
  // The cpu backend builds no pipeline: its checks cost the same cold or warm.
  const conformance::PipelineCost cost = o.backend == "cpu" ? conformance::PipelineCost{} : measurePipelineCost(o, req);
  const conformance::KeySpaceProjection projection =
      conformance::projectKeySpace(r, warmBefore, cost, validKeys, req.targets.size());
  const std::string& state = projection.state;
  const double ratio = projection.ratio, coldPer = projection.coldPerCheck, warmPer = projection.warmPerCheck;
  const double allChecks = projection.allChecks;
  fmt::print("pipelines: this run's were {}: {} of {} checks had their pipeline in {}\n", state, warmBefore, r.checks,
             cache.kept() ? "--pipeline-cache " + cache.dir()
                          : std::string("the cache (a private, empty one: --pipeline-cache DIR keeps pipelines "
                                        "between runs)"));
  if (cost.sample == 0)
    fmt::print("pipeline cost: none (the cpu backend runs the reference itself, no pipeline is built)\n");
  else
    fmt::print(
        "pipeline cost, measured on {} checks in a fresh cache: {:.1f} ms of CPU per check cold, {:.1f} ms warm, "
        "a warm check {:.0f} % of a cold one ({})\n",
        cost.sample, cost.cold * 1e3, cost.warm * 1e3, 100 * ratio,
        o.backend == "opengl"                    ? "the GL driver's shader cache"
        : backend->device().driver == "llvmpipe" ? "Mesa's shader cache; lavapipe's VkPipelineCache holds nothing"
                                                 : "the driver's shader cache and brdfgen's VkPipelineCache");
  const std::string coldNote = warmBefore == 0 ? " <- this run" : "";
  const std::string warmNote = warmBefore == r.checks ? " <- this run" : "";
  fmt::print(
      "projected for the whole key space ({} checks), cold pipelines (an empty cache, e.g. a fresh CI machine): "
      "{}{}\n",
      static_cast<uint64_t>(allChecks), formatDuration(coldPer * allChecks), coldNote);
  fmt::print(
      "projected for the whole key space ({} checks), warm pipelines (--pipeline-cache DIR kept from an "
      "earlier --full run): {}{}\n",
      static_cast<uint64_t>(allChecks), formatDuration(warmPer * allChecks), warmNote);
  fmt::print("which applies: {}\n",
             warmBefore == r.checks
                 ? "warm, for a run whose keys are all in the cache, as this one's were; cold for keys it has not seen"
                 : "cold, unless --pipeline-cache DIR holds every key's pipeline from an earlier run of this brdfgen "
                   "on this driver");
  if (shard)
    fmt::print("per shard of {} (the whole key space split {} ways, at this rate): cold {}, warm {}\n", shard->count,
               shard->count, formatDuration(coldPer * allChecks / double(shard->count)),
               formatDuration(warmPer * allChecks / double(shard->count)));
  cache.save(backend->device());

  if (!o.json.empty()) {
    KeySpaceRun run;
    run.command = "check";
    run.full = o.full;
    run.limit = o.limit;
    run.keySeed = o.keySeed;
    run.selectedKeys = selected.size();
    std::vector<std::string> categories;
    for (size_t c : req.selection.categories) categories.push_back(std::string(vectors::categories()[c].name));
    run.vectors = {{"seed", req.selection.seed},
                   {"random", req.selection.randomCount},
                   {"categories", categories},
                   {"per_check", perCheck},
                   {"api", o.backend}};
    for (const auto& t : req.targets) run.targets.push_back(targetName(t));
    run.shard = shard.value_or(Shard{});
    run.device = backend->device().name;
    nlohmann::json report = resultsHeader(run);
    report.update(
        conformance::keySpaceJson(req, r, projection, cost, warmBefore, validKeys, cache.kept() ? cache.dir() : ""));
    sealResults(report);
    writeFileAtomically(o.json, report.dump(2) + "\n");
  }
  if (!o.junit.empty()) {
    junit.addSweep(req, r, o.backend, backend->device().name);
    junit.write(o.junit);
  }
  return r.failed + r.errors == 0 ? 0 : 1;
}

}  // namespace brdfgen::cli
