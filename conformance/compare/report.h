// Printing a comparison: the terminal tables, report.md, report.json, report.csv and
// error-vs-time.svg (model error, log scale, against relative run time; the Pareto front
// drawn and labeled; presets named). Hand-written SVG, no libraries.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "conformance/compare/compare.h"
#include "gen/io.h"

namespace brdfgen::compare {

std::string formatTable(const CompareResult& r);
std::string toMarkdown(const CompareResult& r, const std::string& command = "");
nlohmann::json toJson(const CompareResult& r, const std::string& command = "");
std::string toCsv(const CompareResult& r);
std::string toSvg(const CompareResult& r);

inline constexpr const char* kReportFiles[] = {"report.md", "report.json", "report.csv", "error-vs-time.svg"};

// Renders all four, then writes each atomically into dir (created when missing): nothing is
// written unless everything rendered. Throws UserError when dir cannot be written.
void writeReports(const CompareResult& r, const std::string& dir, const std::string& command = "");
// The four, report.md ending in `appendix`, added to `set`: the caller commits them with the
// rest of the run's outputs (the pictures), one set.
void addReports(const CompareResult& r, const std::string& dir, const std::string& command, const std::string& appendix,
                OutputSet& set);

}  // namespace brdfgen::compare
