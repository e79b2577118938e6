// `check`: one variant, one language and precision, one device — every vector through
// the device and the reference, judged and tallied per category.
#pragma once
#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/kernel.h"
#include "conformance/verdict.h"
#include "conformance/vectors/vectors.h"
#include "gen/syntax.h"
#include "gen/variant_key.h"

namespace brdfgen::conformance {

struct CheckRequest {
  VariantKey key;
  std::string label;        // preset name or "variant"
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  Api api = Api::vulkan;
  std::string includeText;  // when empty: emitted from the key; else the user's own include
  std::optional<IncludeOrigin> includeOrigin;  // the user's include's file and -I directories
  vectors::Selection selection = vectors::defaultSelection();
  size_t chunk = 1 << 16;   // vectors per dispatch
  size_t keepFailures = 8;  // first failures kept with their inputs
};

struct CategoryTally {
  std::string category;
  uint64_t vectors = 0, pass = 0, warn = 0, fail = 0;
  uint64_t deviceNonFinite = 0;  // device NaN/inf (a failure where the spec forbids it)
  uint64_t modelNonFinite = 0;   // the model itself is NaN/inf: a finding about the model
  uint64_t unbounded = 0;        // vectors where the spec allows any result
  double maxRelError = 0, sumRelError = 0, maxUlpError = 0;
  double meanRelError() const { return vectors ? sumRelError / static_cast<double>(vectors) : 0; }
};

struct Failure {
  std::string category;
  uint64_t index = 0;
  vectors::BrdfInput input{};
  Judgement judgement;
};

struct CheckResult {
  std::string label, key, lang, precision;
  backends::DeviceInfo device;
  std::vector<CategoryTally> categories;  // in selection order
  CategoryTally total;
  std::vector<Failure> failures;          // the first keepFailures, in order
  double wallSeconds = 0, deviceSeconds = 0;
  bool passed() const { return total.fail == 0; }
};

using ProgressFn = std::function<void(uint64_t done, uint64_t total)>;

// Runs the check. `progress(done, total)` is called after each chunk when set.
CheckResult runCheck(const CheckRequest& request, backends::Backend& backend, const ProgressFn& progress = {});

// One path through the suite (include -> kernel -> device), fed chunk by chunk, so several
// paths can run in lockstep over one vector stream and be compared vector by vector.
class PathRun {
 public:
  PathRun(const CheckRequest& request, backends::Backend& backend);
  ~PathRun();
  PathRun(PathRun&&) noexcept;
  // `inputs` are already rounded to the request's precision; fills `outputs` (3 per vector).
  void process(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> categories,
               std::span<float> outputs);
  // The same without copies: room for n inputs in the device's own input memory (valid
  // until processMapped). Write them there, rounded to the request's precision, then
  // processMapped(n, ...) runs and judges them where the device wrote its outputs.
  std::span<vectors::BrdfInput> inputSpace(size_t n);
  void processMapped(size_t n, std::span<const uint8_t> categories);
  CheckResult finish();

 private:
  void judgeAll(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> categories,
                const float* outputs);
  struct State;
  std::unique_ptr<State> s_;
};

// Several paths (same precision) over one stream, plus how far apart the paths land.
struct CrossResult {
  std::vector<CheckResult> paths;
  // Per category (selection order, then "all"): the largest difference between any two
  // paths on one vector, in format spacings, and where both were finite.
  std::vector<std::pair<std::string, double>> maxDisagreementUlps;
};
CrossResult runCross(const std::vector<CheckRequest>& requests, const std::vector<backends::Backend*>& backends,
                     const ProgressFn& progress = {});

}  // namespace brdfgen::conformance
