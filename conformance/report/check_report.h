// Printing check results: the terminal table, the worst vectors in hex-float, JSON.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "conformance/check/check.h"

namespace brdfgen::conformance {

std::string formatCheckTable(const CheckResult& r);
std::string formatFailures(const CheckResult& r);
// One line: "stability: D overflows in fp16: 42 vectors in roughness-zero where filament-mobile's
// own include has 0: a failure (--lenient keeps it a finding)".
std::string describeStabilityRegression(const CheckResult& r, const StabilityRegression& g);
nlohmann::json toJson(const CheckResult& r);

// `check --backend all`: the paths side by side, per category, and how far apart they land.
// `pathNames[i]` names cross.paths[i]; `skipped` lines say which paths did not run and why.
std::string formatCrossTable(const std::string& title, const CrossResult& cross,
                             const std::vector<std::string>& pathNames, const std::vector<std::string>& skipped);

}  // namespace brdfgen::conformance
