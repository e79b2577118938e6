// Splitting `check --full/--limit` and `compile --full/--limit` over several machines
// (`--shard I/N`) and the per-key results file (`--json FILE`) that `brdfgen merge` combines
// (docs/ci.md).
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/variant_key.h"

namespace brdfgen::cli {

struct Shard {
  size_t index = 0, count = 1;
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "I/N" with 0 <= I < N and N >= 1, both whole numbers; one-line UserError otherwise.
Shard parseShard(const std::string& text);

// The keys whose position in `keys` is I modulo N, in their order: the N shards of one
// list are disjoint and together the list. Refuses N above the number of keys (a shard
// would be empty: nothing to run).
std::vector<VariantKey> shardKeys(const std::vector<VariantKey>& keys, Shard shard);

// The identity of this build's key space: FNV-1a 64 over every valid key's text in key
// order, as 16 hex digits. Two builds agree on it exactly when they enumerate the same keys.
std::string keySpaceId();

// What a results file records about the run, besides its per-check results: everything
// `brdfgen merge` compares before it accepts shards as parts of one run.
struct KeySpaceRun {
  std::string command;  // "check" or "compile"
  bool full = false;
  size_t limit = 0;
  std::optional<uint64_t> keySeed;
  size_t selectedKeys = 0;           // keys of the whole (unsharded) selection
  nlohmann::json vectors;            // check: the vector selection; compile: null
  std::vector<std::string> targets;  // "glsl fp32", ...
  Shard shard;
  std::string device;
};

constexpr const char* kResultsFormat = "brdfgen-keyspace-results";
constexpr int kResultsFormatVersion = 1;

// The header fields of a results file (format, version, key space, selection, shard).
nlohmann::json resultsHeader(const KeySpaceRun& run);

// The digest of a results file's "results" array (FNV-1a 64 over its compact JSON text, as 16
// hex digits), stored beside it as "results_digest" by sealResults and recomputed by merge: a
// result edited by hand, or a file cut short and re-closed, no longer matches. It is not a
// signature: whoever can edit the file can recompute it (docs/ci.md).
std::string resultsDigest(const nlohmann::json& results);
void sealResults(nlohmann::json& doc);

// Why the results of a file do not agree with their statuses or with its counts (a "pass"
// with failing vectors, a "failed" count that is not the number of "fail" results), or "".
std::string resultsInconsistency(const nlohmann::json& doc);

}  // namespace brdfgen::cli
