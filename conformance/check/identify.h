// `brdfgen identify`: which variant an include computes. The include runs
// once on the device over the stiff categories and random vectors; then the key space is
// searched on the CPU against the captured outputs (no more device runs): every preset is a
// starting point, and coordinate descent changes one axis at a time while the number of
// in-contract vectors the key admits grows, on a pruning subset first; the best keys are
// then judged on every vector. Equivalent spellings are admitted as in `check --include`.
#pragma once
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/check/check.h"

namespace brdfgen::conformance {

enum class F0Inputs { given, workflow, automatic };

struct IdentifyRequest {
  std::string includeText;
  std::optional<IncludeOrigin> origin;
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  vectors::Selection selection = vectors::defaultSelection();
  size_t subset = 768;  // vectors the search scores keys on (spread over the categories)
  // Where f0 comes from: given (an input of every vector), workflow (the include derives it from
  // the base colour and metalness, mix(0.04, albedo, metalness)), or automatic: the include runs a
  // second time with another f0 in every vector, and workflow is taken when no output changes.
  F0Inputs inputs = F0Inputs::automatic;
  // Stop judging a key on the subset once it can change nothing the search decides (identify.cpp,
  // step 3). false judges every examined key on the whole subset: the same result, slower (the
  // tests and brdfgen_bench compare the two).
  bool stopEarly = true;
};

struct KeyScore {
  VariantKey key;
  // unbounded: vectors on which the key's own model is NaN or inf, or its interval admits anything:
  // no evidence for the key either way, so they count neither as admitted nor as failed (a key
  // whose model is non-finite everywhere would otherwise admit everything). admitted: the other
  // vectors not failed (pass or warn), what the search maximizes.
  uint64_t vectors = 0, admitted = 0, warn = 0, fail = 0, unbounded = 0;
  // Sum over the vectors of min(relError, 1): how far the key's double model is from the device
  // outputs. The last tie-break of the ranking: a clamp whose effect stays inside the tolerance
  // (Filament's D cap at r = 0.045, where D's peak interval is wide in fp32) still moves the
  // model towards the outputs.
  double modelDistance = 0;
  std::vector<std::pair<std::string, uint64_t>> failsPerCategory;
  double failShare() const { return vectors ? double(fail) / double(vectors) : 1.0; }
  double unboundedShare() const { return vectors ? double(unbounded) / double(vectors) : 1.0; }
};

struct IdentifyResult {
  std::vector<KeyScore> ranked;  // best first, judged on every captured in-contract vector
  std::string nearestPreset;
  std::vector<std::string> differsFromPreset;  // "g=smith-separable (preset: smith-correlated)"
  bool workflowInputs = false;                 // the judge took f0 = mix(0.04, albedo, metalness)
  std::string inputsNote;                      // one line when identify chose the workflow by itself
  std::string residue;                         // NO MATCH: where the best key's failures lie, if simple
  size_t keysExamined = 0;
  uint64_t subsetJudgements = 0;  // vectors the search judged, over every key it examined
  uint64_t vectors = 0;
  double deviceSeconds = 0, searchSeconds = 0;
  backends::DeviceInfo device;
  // The best key admits every vector on which its model is bounded, and that is most of them.
  bool matched() const {
    return !ranked.empty() && ranked.front().fail == 0 && ranked.front().unboundedShare() < kMostlyUnbounded;
  }
  // A best key whose model is unbounded on this share of the vectors or more explains too little to
  // be named a match, even with no failure.
  static constexpr double kMostlyUnbounded = 0.5;
};

IdentifyResult identify(const IdentifyRequest& request, backends::Backend& backend);
std::string formatIdentify(const IdentifyResult& r);

}  // namespace brdfgen::conformance
