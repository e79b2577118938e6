// What `check --full/--limit` reports beside its checks: the cost model of a key-space run
// (cold and warm pipelines, projected to every valid key) and the run's results as JSON.
#pragma once
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "conformance/check/sweep.h"

namespace brdfgen::conformance {

// CPU seconds per check of a sample of the run's checks, in a fresh pipeline cache, cold
// and then warm (`sample` checks; 0: no pipeline is built, as on the cpu backend).
struct PipelineCost {
  double cold = 0, warm = 0;
  size_t sample = 0;
};

// The run's mean time per check split into its cold and warm pipelines' shares, and the
// whole key space at each.
struct KeySpaceProjection {
  double warmShare = 0;  // of this run's checks, those whose pipeline was already cached
  double ratio = 1;      // a warm check's cost over a cold one's (the sample's)
  double coldPerCheck = 0, warmPerCheck = 0;
  double allChecks = 0;  // valid keys x targets
  std::string state;     // "cold", "warm", or "mixed (N % warm)"
  double coldSeconds() const { return coldPerCheck * allChecks; }
  double warmSeconds() const { return warmPerCheck * allChecks; }
};

// `warmBefore`: the run's checks whose pipelines an earlier run had cached.
KeySpaceProjection projectKeySpace(const SweepResult& run, size_t warmBefore, const PipelineCost& cost,
                                   size_t validKeys, size_t targets);

// `check --json` of a key-space run: its totals, pipelines, projection, failures and one
// result per (key, target), to be merged into the report's header (cli/shard.h).
nlohmann::json keySpaceJson(const SweepRequest& request, const SweepResult& run, const KeySpaceProjection& projection,
                            const PipelineCost& cost, size_t warmBefore, size_t validKeys, const std::string& cacheDir);

std::string targetName(const Target& target);  // "glsl fp32"

}  // namespace brdfgen::conformance
