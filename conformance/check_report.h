// Printing check results: the terminal table, the worst vectors in hex-float, JSON.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "conformance/check.h"

namespace brdfgen::conformance {

std::string formatCheckTable(const CheckResult& r);
std::string formatFailures(const CheckResult& r);
nlohmann::json toJson(const CheckResult& r);

}  // namespace brdfgen::conformance
