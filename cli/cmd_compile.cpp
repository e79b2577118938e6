// `brdfgen compile`: emit and compile + validate many variants at once, in parallel:
// the pairwise covering set (default), every preset and axis value, every valid key, or the
// first / a seeded sample of N valid keys. Prints failures with their key and message, the
// rate, and for --full/--limit the projected time of the whole key space. Exit 1 on a failure.
#include <fmt/core.h>

#include <algorithm>
#include <map>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "cli/shard.h"
#include "conformance/check/compile_matrix.h"
#include "conformance/report/junit.h"
#include "gen/io.h"
#include "gen/pairwise.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace {

struct CompileOptions {
  bool pairwise = false, allValues = false, full = false;
  size_t limit = 0;
  std::optional<uint64_t> seed;
  std::vector<std::string> langs, precisions;
  unsigned jobs = 0;
  size_t failures = 20;
  std::string junit, json, shard;
};

// --lang x --precision ("all" or nothing: both), in allTargets() order.
std::vector<conformance::Target> targetsOf(const CompileOptions& o) {
  auto wanted = [](const std::vector<std::string>& names, auto parse, auto value) {
    if (names.empty()) return true;
    for (const auto& n : names)
      if (n == "all" || parse(n) == value) return true;
    return false;
  };
  std::vector<conformance::Target> out;
  for (const auto& t : conformance::allTargets())
    if (wanted(o.langs, parseLanguage, t.lang) && wanted(o.precisions, parsePrecision, t.precision)) out.push_back(t);
  // WGSL (naga, in the Node worker) only when named: the default matrix is glslang's.
  if (std::find(o.langs.begin(), o.langs.end(), "wgsl") != o.langs.end())
    for (Precision p : {Precision::fp32, Precision::fp16})
      if (wanted(o.precisions, parsePrecision, p)) out.push_back({Language::wgsl, p});
  return out;
}

}  // namespace

void addCompile(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "compile", "compile and validate many variants in parallel: pairwise set, every value, or every key");
  auto o = std::make_shared<CompileOptions>();
  auto* pairwise = cmd->add_flag("--pairwise", o->pairwise,
                                 "the pairwise covering set: every allowed pair of axis values in some key "
                                 "(default)");
  auto* allValues =
      cmd->add_flag("--all-values", o->allValues, "every preset, and for every axis value a valid key with it");
  auto* full = cmd->add_flag("--full", o->full, "every valid key (see `brdfgen list` for how many)");
  auto* limit = cmd->add_option("--limit", o->limit, "the first N valid keys (with --seed: N drawn at random)")
                    ->check(wholeNumber(1, 1000000000));
  cmd->add_option("--seed", o->seed, "with --limit: draw the N keys uniformly with this seed")
      ->needs(limit)
      ->check(wholeNumber(0, kAnyUint64));
  pairwise->excludes(allValues, full, limit);
  allValues->excludes(full, limit);
  full->excludes(limit);
  cmd->add_option("--lang", o->langs, "glsl, hlsl, wgsl or all (glsl and hlsl), repeatable (default: all)");
  cmd->add_option("--precision", o->precisions, "fp32, fp16 or all, repeatable (default: all)");
  cmd->add_option("-j,--jobs", o->jobs, "compiler threads (default: one per hardware thread)")
      ->check(wholeNumber(0, 1024));
  cmd->add_option("--failures", o->failures, "failures to print (default: 20)")->check(wholeNumber(0, 1000000));
  fileOption(
      cmd->add_option("--junit", o->junit, "also write JUnit XML to FILE: a testsuite per target, a testcase per key"),
      FileRole::outputFile);
  cmd->add_option("--shard", o->shard,
                  "with --full/--limit: compile the I-th of N disjoint parts of the keys (every N-th key from the "
                  "I-th, I from 0)")
      ->type_name("I/N");
  fileOption(cmd->add_option("--json", o->json,
                             "with --full/--limit: also write per-key results to FILE, for `brdfgen merge` of shards"),
             FileRole::outputFile);
  cmd->callback([&run, o] {
    run = [o] {
      const auto targets = targetsOf(*o);
      std::vector<VariantKey> keys;
      std::string what;
      const bool projects = o->full || o->limit > 0;
      if (!o->shard.empty() && !projects)
        throw UserError("--shard I/N splits the key space: give it with --full or --limit N");
      if (!o->json.empty() && !projects) throw UserError("--json FILE goes with --full or --limit N");
      if (!o->json.empty()) requireOutputFile(o->json);
      if (!o->junit.empty()) requireOutputFile(o->junit);
      const std::optional<Shard> shard = o->shard.empty() ? std::nullopt : std::optional(parseShard(o->shard));
      size_t selectedCount = 0;
      if (projects) {
        keys = keySpace(o->full, o->limit, o->seed, what);
        selectedCount = keys.size();
        if (shard) {
          keys = shardKeys(keys, *shard);
          what = fmt::format("shard {}: {} of {}", shard->str(), keys.size(), what);
        }
      } else if (o->allValues) {
        keys = presetAndValueKeys();
        what = "every preset and axis value";
      } else {
        const PairwiseSet set = pairwiseKeys();
        keys = set.keys;
        what = fmt::format("pairwise covering set of {} allowed value pairs", set.allowedPairs);
      }
      std::string targetNames;
      for (const auto& t : targets)
        targetNames += fmt::format("{}{} {}", targetNames.empty() ? "" : ", ", name(t.lang), name(t.precision));
      const size_t validCount = countValidKeys();
      fmt::print("compile: {} keys ({}; {} valid keys in all) x {} targets ({})\n", keys.size(), what, validCount,
                 targets.size(), targetNames);
      std::fflush(stdout);

      Progress bar("compile");
      const auto s =
          conformance::compileKeys(keys, targets, o->jobs, [&](size_t done, size_t total) { bar.update(done, total); });
      bar.finish();
      for (size_t i = 0; i < s.failures.size() && i < o->failures; ++i) {
        const auto& f = s.failures[i];
        fmt::print("FAIL {} {} {}: {}\n", name(f.target.lang), name(f.target.precision), f.key.str(), f.message);
      }
      if (s.failures.size() > o->failures)
        fmt::print("... and {} more failures (--failures N prints more)\n", s.failures.size() - o->failures);
      const double keysPerSecond = s.seconds > 0 ? keys.size() / s.seconds : 0;
      fmt::print(
          "compiled {} shaders ({} keys) on {} threads in {:.2f} s: {:.1f} shaders/s, {:.1f} keys/s; {} failed\n",
          s.shaders, keys.size(), s.threads, s.seconds, s.seconds > 0 ? s.shaders / s.seconds : 0, keysPerSecond,
          s.failures.size());
      if (projects && keysPerSecond > 0) {
        fmt::print("projected for the whole key space ({} valid keys x {} targets) at this rate: {}\n", validCount,
                   targets.size(), formatDuration(validCount / keysPerSecond));
        // compile stops at validated SPIR-V: no device pipeline is built, so no pipeline cache
        // is read or filled and the figure is the same for a cold or a warm cache.
        fmt::print(
            "pipelines: none built (glslang + SPIRV-Tools only), so the projection is the same cold or warm; "
            "`check --limit N` measures the device's pipelines cold and warm\n");
        if (shard)
          fmt::print("per shard of {} (the whole key space split {} ways, at this rate): {}\n", shard->count,
                     shard->count, formatDuration(validCount / keysPerSecond / double(shard->count)));
      }
      if (!o->json.empty()) {
        KeySpaceRun runInfo;
        runInfo.command = "compile";
        runInfo.full = o->full;
        runInfo.limit = o->limit;
        runInfo.keySeed = o->seed;
        runInfo.selectedKeys = selectedCount;
        for (const auto& t : targets) runInfo.targets.push_back(fmt::format("{} {}", name(t.lang), name(t.precision)));
        runInfo.shard = shard.value_or(Shard{});
        nlohmann::json report = resultsHeader(runInfo);
        std::map<std::pair<std::string, size_t>, std::string> failed;
        for (const auto& f : s.failures) {
          size_t t = 0;
          while (t < targets.size() &&
                 !(targets[t].lang == f.target.lang && targets[t].precision == f.target.precision))
            ++t;
          failed[{f.key.str(), t}] = f.message;
        }
        nlohmann::json results = nlohmann::json::array();
        for (const auto& k : keys)
          for (size_t t = 0; t < targets.size(); ++t) {
            nlohmann::json j = {{"key", k.str()}, {"target", runInfo.targets[t]}};
            const auto it = failed.find({k.str(), t});
            j["status"] = it == failed.end() ? "pass" : "fail";
            if (it != failed.end()) j["error"] = it->second;
            results.push_back(j);
          }
        report.update({{"keys", keys.size()},
                       {"shaders", s.shaders},
                       {"failed", s.failures.size()},
                       {"seconds", s.seconds},
                       {"threads", s.threads},
                       {"results", results}});
        sealResults(report);
        writeFileAtomically(o->json, report.dump(2) + "\n");
      }
      if (!o->junit.empty()) {
        conformance::junit::Report junit("compile");
        junit.addCompile(keys, targets, s);
        junit.write(o->junit);
      }
      return s.failures.empty() ? 0 : 1;
    };
  });
}

}  // namespace brdfgen::cli
