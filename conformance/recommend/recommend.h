// `brdfgen recommend`: for a scene (or a preset's whole contract domain) in one language and
// precision, the cheapest BRDF variant whose model error against compare's ground truth stays
// within a budget on the scene's domain and that the device computes without NaN/inf there
// (docs/recommend.md). Parts, each reused from where it lives:
//   domain       domain.h (the scene's lights and material facts, the stiff categories)
//   model error  compare's TruthTable and measureModelError, held to budget.h
//   claims       properties' claimsOf (--keep)
//   search       identify's idea: every preset a starting point, coordinate descent one axis at a
//                time, scored on a subset first; here the score is the static cost among the keys
//                within the budget
//   stability    check's judge (PathRun, CheckRequest::requireStable) on the domain's vectors
//   conformance  the same run's verdicts, and for a scene the specialized include (emitScene,
//                runScene, judgeScene) on records of the scene
//   cost         SPIR-V counts after spirv-opt -O (compare's staticCost or sceneKernelCost), and
//                compare's interleaved device timing (runCompare) of the finalists
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/compare/compare.h"
#include "conformance/recommend/budget.h"
#include "conformance/recommend/domain.h"
#include "gen/compiler.h"
#include "gen/scene.h"

namespace brdfgen::recommend {

enum class Search { presets, axes };
enum class RankBy { staticCost, device };

struct RecommendRequest {
  std::optional<Scene> scene;  // else the contract's domain, and `preset` is the baseline
  std::string preset;          // without a scene: the preset the candidates are compared with
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  Budget budget;
  std::vector<std::string> keep;  // claims every candidate must make (propertyNames())
  Search search = Search::axes;
  std::vector<VariantKey> candidates;  // when given, exactly these instead of a search
  uint64_t vectors = 2000, seed = 1;   // random vectors of the domain; the stiff categories run in full
  StiffCategories stiff;               // the stiff categories of the domain (default: every in-contract one)
  size_t subset = 512;                 // vectors the axes search scores keys on
  RankBy rank = RankBy::staticCost;
  int rounds = 9;  // compare's timing rounds over the finalists (0: no device timing)
};

// --keep's names, as `properties` reports them.
const std::vector<std::string>& propertyNames();

// The scalar the static ranking orders by: arithmetic + branches + 4 x transcendental + 3 x division.
// The weights follow GPU throughput, not lavapipe's: a transcendental (exp, log, pow, sqrt,
// inversesqrt) runs on the special-function units at a quarter of the FMA rate (NVIDIA SMs since
// Maxwell: 16 SFU lanes to 64 FP32 lanes per SM; AMD RDNA: transcendentals at 1/4 rate), and a
// division is a reciprocal there plus a multiply (its 1 in arithmetic + 3).
double weightedCost(const InstructionCounts& c);

enum class Status {
  recommended,
  costlier,       // in budget and (where it ran) stable and conformant, but the winner costs less
  overBudget,     // a bound does not hold
  lacksClaim,     // a --keep property it does not claim
  unstable,       // the device returns NaN/inf where the model is finite
  notConformant,  // the device fails the interval model (the generic or the specialized include)
  invalid,        // cannot be emitted or compiled for the target
};
std::string_view name(Status s);

struct Candidate {
  VariantKey key;
  std::string label;  // the preset's name, or "" for another key
  bool wholeDomain = false;
  compare::ModelError model;  // on the whole domain when wholeDomain, else on the subset
  std::vector<Miss> misses;
  uint64_t modelNonFinite = 0;      // the model itself is NaN/inf: a finding about the formula, as in check
  std::string modelNonFiniteWhere;  // "opposite 10, grazing 3"
  std::string units;                // the light-unit line when the variant is not radiometric (compare's findings)
  std::optional<InstructionCounts> counts;
  double cost = 0;  // weightedCost(counts)
  bool onDevice = false;
  uint64_t deviceVectors = 0, unstable = 0, deviceNonFinite = 0, fail = 0;
  std::string unstableWhere;  // "mirror 12 (D)" ...
  // Per term that overflowed (unstableTerm), the axes that compute it: a key with the same values
  // on one group overflows there too.
  std::vector<std::vector<Axis>> culprits;
  uint64_t sceneVectors = 0, sceneFail = 0, sceneNonFinite = 0;
  std::optional<compare::Timing> timing;  // relative to the baseline (the scene's preset)
  Status status = Status::overBudget;
  std::string reason;
  bool pareto = false;
  std::string name() const { return label.empty() ? key.str() : label; }
};

struct RecommendResult {
  backends::DeviceInfo device;
  std::string target;  // the scene file, or "preset P"
  std::string domain;  // its description
  uint64_t domainVectors = 0, subsetVectors = 0;
  std::string lang, precision;
  Budget budget;
  std::vector<std::string> keep;
  Search search = Search::axes;
  RankBy rank = RankBy::staticCost;
  std::vector<Candidate> candidates;  // the winner first, then in-budget by cost, then the rest, closest first
  std::optional<size_t> winner;       // index into candidates (0 when there is one)
  std::string baseline;               // the scene's preset (or its key), or --preset
  size_t baselineIndex = 0;
  size_t keysExamined = 0, validKeys = 0, onDevice = 0;
  double searchSeconds = 0, deviceSeconds = 0, wallSeconds = 0;
  bool timed = false;  // the finalists ran compare's interleaved timing
  int rounds = 0, roundsAgreeing = 0;
  double pairsAgreeing = 1;
  std::string closest;  // no winner: the closest candidate and by how much it misses
};

// Checks what needs no device (UserError, exit 2): a budget and the scene's or the preset's
// units, the --keep names. recommend() calls it first.
void validate(const RecommendRequest& request);

RecommendResult recommend(const RecommendRequest& request, backends::Backend& backend,
                          const compare::ProgressFn& progress = {});

}  // namespace brdfgen::recommend
