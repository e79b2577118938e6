#include "cli/shard.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>

#include "gen/version.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace {
std::optional<size_t> wholeNumberOf(std::string_view text) {
  if (text.empty() || text.size() > 12 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  size_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return v;
}
}  // namespace

Shard parseShard(const std::string& text) {
  const std::string shown = text.size() > 24 ? text.substr(0, 24) + "..." : text;
  const size_t slash = text.find('/');
  const auto index = slash == std::string::npos ? std::nullopt : wholeNumberOf(std::string_view(text).substr(0, slash));
  const auto count =
      slash == std::string::npos ? std::nullopt : wholeNumberOf(std::string_view(text).substr(slash + 1));
  if (!index || !count)
    throw UserError(
        fmt::format("--shard {}: expected I/N, two whole numbers (e.g. --shard 0/4 is the first of 4)", shown));
  if (*count < 1) throw UserError(fmt::format("--shard {}: N must be at least 1", shown));
  if (*index >= *count)
    throw UserError(fmt::format("--shard {}: I must be in [0, {}] (shards are numbered from 0)", shown, *count - 1));
  return {*index, *count};
}

std::vector<VariantKey> shardKeys(const std::vector<VariantKey>& keys, Shard shard) {
  if (shard.count > keys.size())
    throw UserError(fmt::format("--shard {}: only {} keys to split, so N must be at most {}", shard.str(), keys.size(),
                                keys.size()));
  std::vector<VariantKey> out;
  for (size_t i = shard.index; i < keys.size(); i += shard.count) out.push_back(keys[i]);
  return out;
}

std::string keySpaceId() {
  // The definition's digest, not an enumeration: 4.4 million keys' text took seconds per process.
  return fmt::format("{:016x}", keySpaceDigest());
}

nlohmann::json resultsHeader(const KeySpaceRun& run) {
  nlohmann::json selection = {{"how", run.full      ? "full"
                                      : run.keySeed ? "seeded"
                                                    : "first"},
                              {"keys", run.selectedKeys}};
  selection["limit"] = run.full ? nlohmann::json(nullptr) : nlohmann::json(run.limit);
  selection["key_seed"] = run.keySeed ? nlohmann::json(*run.keySeed) : nlohmann::json(nullptr);
  return {{"format", kResultsFormat},
          {"format_version", kResultsFormatVersion},
          {"command", run.command},
          {"brdfgen_version", kVersion},
          {"key_space", {{"id", keySpaceId()}, {"valid_keys", countValidKeys()}}},
          {"selection", selection},
          {"vector_selection", run.vectors},
          {"target_list", run.targets},
          {"shard", {{"index", run.shard.index}, {"count", run.shard.count}}},
          {"device", run.device}};
}

std::string resultsDigest(const nlohmann::json& results) {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64's offset basis
  for (const unsigned char c : results.dump()) {
    h ^= c;
    h *= 0x100000001b3ull;  // FNV-1a 64's prime
  }
  return fmt::format("{:016x}", h);
}

void sealResults(nlohmann::json& doc) { doc["results_digest"] = resultsDigest(doc.at("results")); }

std::string resultsInconsistency(const nlohmann::json& doc) {
  const nlohmann::json& results = doc.at("results");
  size_t pass = 0, fail = 0, error = 0;
  if (!results.is_array()) return "its results are not a list";
  for (size_t i = 0; i < results.size(); ++i) {
    const nlohmann::json& r = results[i];
    if (!r.is_object()) return fmt::format("result {} is not an object", i);
    // The types first, so that what reads a result later (merge) reads what it expects.
    for (const char* field : {"key", "target", "status"})
      if (!r.contains(field) || !r[field].is_string()) return fmt::format("result {} has no string \"{}\"", i, field);
    if (r.contains("error") && !r["error"].is_string()) return fmt::format("result {}'s error is not a string", i);
    for (const char* field : {"vectors", "pass", "warn", "fail"})
      if (r.contains(field) && !r[field].is_number_unsigned())
        return fmt::format("result {}'s {} is not a whole number", i, field);
    const std::string status = r["status"].get<std::string>();
    const auto count = [&](const char* field) -> uint64_t {
      const auto it = r.find(field);
      return it != r.end() && it->is_number_unsigned() ? it->get<uint64_t>() : 0;
    };
    if (status == "pass") {
      ++pass;
      if (count("fail") > 0 || r.contains("error"))
        return fmt::format("result {} ({} {}) says pass with {} failing vectors{}", i, r.value("target", "?"),
                           r.value("key", "?"), count("fail"), r.contains("error") ? " and an error" : "");
    } else if (status == "fail") {
      ++fail;
    } else if (status == "error") {
      ++error;
      if (!r.contains("error")) return fmt::format("result {} says error but gives none", i);
    } else {
      return fmt::format("result {} has status '{}' (pass, fail or error)", i, status);
    }
    if (r.contains("vectors") && count("pass") + count("warn") + count("fail") > count("vectors"))
      return fmt::format("result {} counts more pass, warn and fail than its {} vectors", i, count("vectors"));
  }
  const auto says = [&](const char* field, size_t actual) -> std::string {
    const auto it = doc.find(field);
    if (it == doc.end() || (it->is_number_unsigned() && it->get<uint64_t>() == actual)) return "";
    return fmt::format("it says {} {} but its results hold {}", it->dump(), field, actual);
  };
  for (const std::string& why :
       {says("checks", results.size()), says("passed", pass),
        says("failed", doc.value("command", "") == "compile" ? fail + error : fail), says("errors", error)})
    if (!why.empty()) return why;
  return "";
}

}  // namespace brdfgen::cli
