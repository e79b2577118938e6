// Explaining a failing check: which single change of the key makes the
// failing vectors pass. Every failing vector kept by the check (up to a sample) is judged
// again against each one-axis neighbour of the key (each other value of each axis), on the
// CPU, with the device's own outputs: no device run. A neighbour explains the failures when
// they pass under it while the passing vectors sampled keep passing.
#pragma once
#include <string>
#include <vector>

#include "conformance/check/check.h"

namespace brdfgen::conformance {

struct NeighbourScore {
  std::string change;                            // "g=smith-correlated"
  uint64_t failuresExplained = 0, failures = 0;  // sampled failures that pass or warn under it
  uint64_t noEvidence = 0;  // sampled failures it cannot judge (its interval admits anything): in neither count
  uint64_t passingKept = 0, passing = 0;                               // sampled passing vectors still passing
  std::vector<std::pair<std::string, uint64_t>> explainedPerCategory;  // of the sampled failures
};

struct Explanation {
  uint64_t failures = 0, neighbours = 0;
  std::vector<NeighbourScore> ranked;  // best first
  bool explained = false;              // the best neighbour explains every sampled failure
};

Explanation explainFailures(const CheckResult& result, const VariantKey& key, Precision precision);
std::string formatExplanation(const Explanation& e);

}  // namespace brdfgen::conformance
