// `check`'s options, shared by its two modes: the variants given (cli/cmd_check.cpp) and the
// key space (`--full` / `--limit`, cli/check_key_space.cpp).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/options.h"
#include "conformance/vectors/vectors.h"

namespace brdfgen::cli {

struct CheckOptions {
  VariantOptions variants;
  std::string backend = "vulkan", device, json, junit;
  bool backendGiven = false;      // without --backend, WGSL runs on naga (Vulkan) and on Dawn
  std::string stage = "compute";  // compute, fragment or all
  IncludeOptions include;
  bool allowSkip = false;
  std::vector<std::string> categories;
  uint64_t count = 100000, seed = 1;
  size_t failures = 8;
  // --full / --limit: the key space (conformance/check/sweep.h)
  bool full = false;
  size_t limit = 0;
  std::optional<uint64_t> keySeed;
  unsigned jobs = 1;
  bool countGiven = false;
  std::string shard, pipelineCache;  // --shard I/N, --pipeline-cache DIR
  // the contract's domain, stability, include mode (docs/tolerance.md)
  bool strictDomain = false, requireStable = false, lenient = false, ownSpelling = false;
  std::string inputs = "given";
  bool timing = false;     // --timing: where each check's time went
  bool fullJudge = false;  // --full-judge: every vector's interval (no filter), the resolution over all
};

// The default random vectors of one check in a sweep: the stiff categories carry the
// edge cases; a few random ones keep the bulk of the domain in view.
constexpr uint64_t kSweepRandomVectors = 1000;

// The vectors the options select (--categories, --count, --seed).
vectors::Selection selectionOf(const CheckOptions& o);

// --full / --limit N: every (key, target) checked on several threads; the rate and the
// projected time for the whole key space, cold and warm; --shard I/N takes every N-th key.
int checkKeySpace(const CheckOptions& o);

}  // namespace brdfgen::cli
