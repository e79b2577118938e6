// `brdfgen merge A.json B.json ... -o all.json`: the shards of one `check --full/--limit
// --shard I/N --json FILE` run (or `compile`'s) combined into the file one unsharded run
// would have written, per key, in key order (docs/ci.md). Shards of different key spaces,
// brdfgen versions, selections or seeds are refused; missing shards are an error unless
// --allow-partial; a shard given twice is an error. Exit 0 every check passed, 1 a check
// failed or could not run, 2 bad input, 3 nothing to merge ran.
#include <fmt/core.h>

#include <map>
#include <set>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "cli/shard.h"
#include "gen/input_file.h"
#include "gen/io.h"
#include "gen/version.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace {

struct MergeOptions {
  std::vector<std::string> files;
  std::string output;
  bool allowPartial = false;
  size_t failures = 20;
};

struct ShardFile {
  std::string path;
  nlohmann::json doc;
  Shard shard;
};

ShardFile readShard(const std::string& path) {
  ShardFile f;
  f.path = path;
  const std::string text = readInputFile(path, InputKind::shard);
  try {
    f.doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw UserError(path + ": not JSON; give the files `check --json FILE` wrote");
  }
  if (!f.doc.is_object() || f.doc.value("format", "") != kResultsFormat)
    throw UserError(path + ": not a brdfgen results file (no \"format\": \"" + kResultsFormat +
                    "\"); give the files `check --full/--limit --json FILE` wrote");
  if (f.doc.value("format_version", 0) != kResultsFormatVersion)
    throw UserError(fmt::format("{}: results format version {}, this brdfgen reads {}", path,
                                f.doc.value("format_version", 0), kResultsFormatVersion));
  try {
    f.shard = {f.doc.at("shard").at("index").get<size_t>(), f.doc.at("shard").at("count").get<size_t>()};
    if (f.shard.count < 1 || f.shard.index >= f.shard.count) throw UserError("");
    if (!f.doc.at("results").is_array()) throw UserError("");
  } catch (const std::exception&) {
    throw UserError(path + ": its shard or results fields are missing or malformed");
  }
  // The file is what the run wrote: its results match their digest, and their statuses agree
  // with their counts and with the file's totals (cli/shard.h says what this cannot detect).
  const auto digest = f.doc.find("results_digest");
  if (digest == f.doc.end() || !digest->is_string())
    throw UserError(path + ": no results_digest; give the files `check --json FILE` or `compile --json FILE` wrote");
  if (*digest != resultsDigest(f.doc["results"]))
    throw UserError(path + ": its results do not match their results_digest (edited or cut short?); rerun its shard");
  if (const std::string why = resultsInconsistency(f.doc); !why.empty())
    throw UserError(path + ": " + why + "; the file was edited: rerun its shard");
  return f;
}

// The fields that must agree between shards of one run, with what to call them.
const std::vector<std::pair<const char*, const char*>> kSameRun = {
    {"command", "command"},
    {"brdfgen_version", "brdfgen version"},
    {"key_space", "key space"},
    {"selection", "key selection (--full/--limit/--key-seed)"},
    {"vector_selection", "vectors (--vectors/--seed/--category)"},
    {"target_list", "targets (--lang/--precision)"},
};

std::string brief(const nlohmann::json& j) {
  std::string s = j.dump();
  return s.size() > 80 ? s.substr(0, 80) + "..." : s;
}

int runMerge(const MergeOptions& o) {
  requireOutputFile(o.output);
  std::vector<ShardFile> shards;
  for (const auto& path : o.files) shards.push_back(readShard(path));
  const ShardFile& first = shards.front();
  for (const ShardFile& f : shards) {
    for (const auto& [field, what] : kSameRun)
      if (f.doc.value(field, nlohmann::json()) != first.doc.value(field, nlohmann::json()))
        throw UserError(fmt::format("{} and {} are not shards of one run: different {} ({} vs {})", first.path, f.path,
                                    what, brief(first.doc.value(field, nlohmann::json())),
                                    brief(f.doc.value(field, nlohmann::json()))));
    if (f.shard.count != first.shard.count)
      throw UserError(fmt::format("{} and {} are not shards of one run: shard {} vs shard {}", first.path, f.path,
                                  first.shard.str(), f.shard.str()));
  }
  // The files must come from this build's key space, so that each shard's keys can be
  // recomputed and checked: a file edited or cut short is refused, not merged.
  if (first.doc["brdfgen_version"] != kVersion || first.doc["key_space"]["id"] != keySpaceId())
    throw UserError(fmt::format(
        "{} was written by brdfgen {} (key space {}); this is brdfgen {} (key space {}): "
        "merge with the brdfgen that ran the shards",
        first.path, brief(first.doc["brdfgen_version"]), brief(first.doc["key_space"]["id"]), kVersion, keySpaceId()));
  const size_t count = first.shard.count;
  std::map<size_t, const ShardFile*> byIndex;
  for (const ShardFile& f : shards) {
    auto [it, fresh] = byIndex.emplace(f.shard.index, &f);
    if (!fresh)
      throw UserError(fmt::format("shard {} is given twice ({} and {}); give each shard once", f.shard.str(),
                                  it->second->path, f.path));
  }
  std::vector<std::string> missing;
  for (size_t i = 0; i < count; ++i)
    if (!byIndex.count(i)) missing.push_back(Shard{i, count}.str());
  std::string missingList;
  for (const auto& m : missing) missingList += (missingList.empty() ? "" : ", ") + m;
  if (!missing.empty() && !o.allowPartial)
    throw UserError(fmt::format("{} of {} shards missing: {} (--allow-partial merges the shards there are)",
                                missing.size(), count, missingList));

  // The whole selection, recomputed, so every shard's keys are checked against its share.
  const nlohmann::json& sel = first.doc["selection"];
  std::string what;
  const bool full = sel.value("how", "") == "full";
  std::optional<uint64_t> seed;
  if (sel.contains("key_seed") && !sel["key_seed"].is_null()) seed = sel["key_seed"].get<uint64_t>();
  const std::vector<VariantKey> all = keySpace(full, full ? 0 : sel.value("limit", size_t(0)), seed, what);
  if (all.size() != sel.value("keys", size_t(0)))
    throw UserError(
        fmt::format("{}: its selection names {} keys but selects {} here", first.path, brief(sel["keys"]), all.size()));
  const std::vector<std::string> targets = first.doc["target_list"].get<std::vector<std::string>>();
  // results in unsharded order: key position x target
  std::vector<nlohmann::json> merged(all.size() * targets.size());
  std::vector<uint8_t> present(merged.size(), 0);
  std::set<std::string> devices;
  for (const auto& [index, f] : byIndex) {
    devices.insert(f->doc.value("device", ""));
    const nlohmann::json& results = f->doc["results"];
    size_t expected = 0;
    for (size_t k = index; k < all.size(); k += count) expected += targets.size();
    if (results.size() != expected)
      throw UserError(fmt::format("{}: {} results, but shard {} of these {} keys x {} targets has {}", f->path,
                                  results.size(), f->shard.str(), all.size(), targets.size(), expected));
    size_t r = 0;
    for (size_t k = index; k < all.size(); k += count)
      for (size_t t = 0; t < targets.size(); ++t, ++r) {
        const nlohmann::json& res = results[r];
        if (!res.is_object() || res.value("key", "") != all[k].str() || res.value("target", "") != targets[t])
          throw UserError(fmt::format("{}: result {} is {} {}, but shard {}'s is {} {}", f->path, r,
                                      res.is_object() ? res.value("target", "?") : "?",
                                      res.is_object() ? res.value("key", "?") : "?", f->shard.str(), targets[t],
                                      all[k].str()));
        merged[k * targets.size() + t] = res;
        present[k * targets.size() + t] = 1;
      }
  }
  nlohmann::json out = first.doc;
  for (const char* timing :
       {"seconds", "checks_per_minute", "threads", "pipelines", "projection", "shaders_per_second"})
    out.erase(timing);
  out["shard"] = {{"index", nullptr}, {"count", count}, {"merged", nlohmann::json::array()}};
  for (const auto& [index, f] : byIndex) out["shard"]["merged"].push_back(index);
  out["partial"] = !missing.empty();
  out["missing_shards"] = missing;
  if (devices.size() > 1) {
    out["device"] = nlohmann::json(devices);
    fmt::print(stderr, "brdfgen: note: the shards ran on {} different devices: {}\n", devices.size(),
               brief(nlohmann::json(devices)));
  }
  nlohmann::json results = nlohmann::json::array();
  size_t checks = 0, passed = 0, failed = 0, errors = 0;
  uint64_t vectors = 0;
  std::vector<std::string> failing;
  for (size_t i = 0; i < merged.size(); ++i) {
    if (!present[i]) continue;
    const nlohmann::json& res = merged[i];
    ++checks;
    const std::string status = res.value("status", "");
    vectors += res.value("vectors", uint64_t(0));
    if (status == "pass") {
      ++passed;
    } else {
      (status == "error" ? errors : failed) += 1;
      failing.push_back(
          fmt::format("{} {} {}{}", status == "error" ? "ERROR" : "FAIL", res.value("target", ""), res.value("key", ""),
                      res.contains("error")  ? ": " + res.value("error", "")
                      : res.contains("fail") ? fmt::format(": {} of {} vectors failed", res.value("fail", uint64_t(0)),
                                                           res.value("vectors", uint64_t(0)))
                                             : std::string()));
    }
    results.push_back(res);
  }
  out["results"] = results;
  out["results_digest"] = resultsDigest(results);
  out["checks"] = checks;
  out["passed"] = passed;
  out["failed"] = failed;
  out["errors"] = errors;
  out["keys"] = checks / std::max<size_t>(targets.size(), 1);
  if (out.contains("vectors")) out["vectors"] = vectors;
  if (out.contains("shaders")) out["shaders"] = checks;
  if (out.contains("failures")) {  // the shards' failing checks with their details, in key order
    std::map<std::pair<size_t, size_t>, nlohmann::json> details;
    std::map<std::string, size_t> position;
    for (size_t k = 0; k < all.size(); ++k) position[all[k].str()] = k;
    for (const auto& [index, f] : byIndex)
      for (const auto& d : f->doc.value("failures", nlohmann::json::array())) {
        const std::string target = d.value("lang", "") + " " + d.value("precision", "");
        const auto t = std::find(targets.begin(), targets.end(), target) - targets.begin();
        details.emplace(std::pair{position[d.value("key", "")], size_t(t)}, d);
      }
    out["failures"] = nlohmann::json::array();
    for (auto& [where, d] : details) out["failures"].push_back(d);
  }
  const std::string command = first.doc.value("command", "check");
  fmt::print("merge: {} of {} shards of `{}` over {} ({} keys x {} targets)\n", byIndex.size(), count, command, what,
             all.size(), targets.size());
  for (size_t i = 0; i < failing.size() && i < o.failures; ++i) fmt::print("{}\n", failing[i]);
  if (failing.size() > o.failures)
    fmt::print("... and {} more failing checks (--failures N prints more)\n", failing.size() - o.failures);
  fmt::print("merged {} checks: {} passed, {} failed, {} could not run{}\n", checks, passed, failed, errors,
             missing.empty() ? "" : fmt::format(" (partial: shards {} missing)", missingList));
  if (!missing.empty())
    fmt::print(stderr, "brdfgen: note: --allow-partial: merged without shards {}; the result covers {} of {} keys\n",
               missingList, checks / std::max<size_t>(targets.size(), 1), all.size());
  writeFileAtomically(o.output, out.dump(2) + "\n");
  if (checks == 0) {
    std::fflush(stdout);
    fmt::print(stderr, "brdfgen: nothing ran: the merged shards hold no checks (exit 3)\n");
    return 3;
  }
  return failed + errors == 0 ? 0 : 1;
}

}  // namespace

void addMerge(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("merge",
                                 "combine the --json results of `check --full/--limit --shard I/N` (or compile's) "
                                 "into one run's");
  auto o = std::make_shared<MergeOptions>();
  fileOption(cmd->add_option("files", o->files, "the shards' results files (check/compile --json FILE)"),
             FileRole::inputFile)
      ->required();
  fileOption(cmd->add_option("-o,--output", o->output, "the merged results file"), FileRole::outputFile)->required();
  cmd->add_flag("--allow-partial", o->allowPartial,
                "merge although shards are missing (default: missing shards are an error, exit 2); the file says "
                "which are missing");
  cmd->add_option("--failures", o->failures, "failing checks to print (default: 20)")->check(wholeNumber(0, 1000000));
  cmd->footer(
      "Exit status: 0 every merged check passed; 1 a check failed or could not run; 2 bad input or error (shards "
      "of different runs, a shard missing or given twice; one line on stderr, nothing written); 3 the shards hold "
      "no checks.");
  cmd->callback([&run, o] { run = [o] { return runMerge(*o); }; });
}

}  // namespace brdfgen::cli
