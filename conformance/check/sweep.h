// `check --full` / `--limit N`: the suite over many variant keys at once. Each (key,
// target) is one check — emit, compile, load on the device (lavapipe's LLVM JIT), run the
// stiff categories and a few random vectors, judge them on every hardware thread — and
// `jobs` checks may run at once.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "conformance/check/check.h"
#include "conformance/variant_under_test.h"

namespace brdfgen::conformance {

struct SweepRequest {
  std::vector<VariantKey> keys;
  std::vector<Target> targets;
  vectors::Selection selection;
  Api api = Api::vulkan;
  // Checks at once. Each check already judges on every hardware thread, and lavapipe
  // (Mesa 22.3) JITs on its one queue thread; with 2 at once, one run in three or four
  // spent ~10x more time in LLVM (measured, cause not found: docs/compile-rate.md), so 1.
  unsigned jobs = 1;
  size_t keepFailures = 20;  // failing checks kept with their results
};

struct SweepFailure {
  VariantKey key;
  Target target;
  std::string error;   // the check could not run (compile or load failed): why
  CheckResult result;  // otherwise: the failing result (its first failures included)
};

// One (key, target) check's outcome, as `check --json` records it per key for `brdfgen merge`.
struct SweepCheck {
  enum class Status { pass, fail, error } status = Status::pass;
  uint64_t vectors = 0, pass = 0, warn = 0, fail = 0;
  std::string error;   // status error: why the check could not run
  double seconds = 0;  // wall time of the whole check: emit, compile, pipeline, run, judge
};
const char* name(SweepCheck::Status);

struct SweepResult {
  size_t checks = 0, passed = 0, failed = 0, errors = 0;  // checks = keys x targets run
  uint64_t vectors = 0;
  double seconds = 0;
  unsigned threads = 0;
  std::vector<SweepFailure> failures;  // the first keepFailures, in (key, target) order
  std::vector<SweepCheck> results;     // every check, in (key, target) order
  double checksPerMinute() const { return seconds > 0 ? checks * 60.0 / seconds : 0; }
};

// `progress(done, total)` after each check, from any thread (serialized).
SweepResult runSweep(const SweepRequest& request, backends::Backend& backend,
                     const std::function<void(size_t, size_t)>& progress = {});

}  // namespace brdfgen::conformance
