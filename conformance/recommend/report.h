// recommend's output: the terminal report and the JSON (docs/recommend.md).
#pragma once
#include <string>

#include "conformance/recommend/recommend.h"

namespace brdfgen::recommend {

// The recommendation, the Pareto front, and every other candidate measured on the whole domain
// with the reason it lost (the keys only the subset saw are counted by reason).
std::string formatReport(const RecommendResult& r);
std::string toJson(const RecommendResult& r, const std::string& commandLine);

}  // namespace brdfgen::recommend
