// The one precision table (model/precision.h) against docs/tolerance.md's
// table: the same rows in the same order, and every cell of the document is what
// describe() says of the C++ allowance, so changing a number in either (2.5 ULP, 2^-21, ...)
// without the other fails here. Also: the warn tier has one source, and formatOf.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "conformance/judge/verdict.h"
#include "model/interval.h"
#include "model/precision.h"

namespace brdfgen::ref {
namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The cells of a Markdown table row; "\|" stays inside its cell.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 1; i < line.size(); ++i) {  // past the leading '|'
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cur += "\\|";
      ++i;
    } else if (line[i] == '|') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return out;
}

// The rows of the table under "## The precision table" whose header begins `header` (header and
// rule excluded): "| operation" (Vulkan's), "| WGSL operation" (WGSL's).
std::vector<std::vector<std::string>> documentedTable(const std::string& header = "| operation") {
  std::ifstream f(std::string(BRDFGEN_SOURCE_DIR) + "/docs/tolerance.md");
  std::string line;
  bool inSection = false, inTable = false;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(f, line)) {
    if (line.rfind("## ", 0) == 0) inSection = line == "## The precision table";
    if (!inSection) continue;
    if (line.rfind(header, 0) == 0) {
      inTable = true;
      std::getline(f, line);  // the |---| rule
      continue;
    }
    if (inTable && line.rfind("|", 0) != 0) break;
    if (inTable) rows.push_back(cells(line));
  }
  return rows;
}

TEST(PrecisionTable, MirrorsDocsToleranceRowForRow) {
  const auto rows = documentedTable();
  ASSERT_EQ(rows.size(), kPrecisionTable.size()) << "docs/tolerance.md's precision table and kPrecisionTable";
  for (size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(std::string(kPrecisionTable[i].operations));
    ASSERT_EQ(rows[i].size(), 3u);
    EXPECT_EQ(rows[i][0], kPrecisionTable[i].operations);
    EXPECT_EQ(rows[i][1], describe(kPrecisionTable[i].fp32));
    EXPECT_EQ(rows[i][2], describe(kPrecisionTable[i].fp16));
  }
  const auto wgsl = documentedTable("| WGSL operation");
  ASSERT_EQ(wgsl.size(), kPrecisionTable.size()) << "docs/tolerance.md's WGSL precision table and kPrecisionTable";
  for (size_t i = 0; i < wgsl.size(); ++i) {
    SCOPED_TRACE(std::string(kPrecisionTable[i].wgslOperations));
    ASSERT_EQ(wgsl[i].size(), 3u);
    EXPECT_EQ(wgsl[i][0], kPrecisionTable[i].wgslOperations);
    EXPECT_EQ(wgsl[i][1], describe(kPrecisionTable[i].wgsl32));
    EXPECT_EQ(wgsl[i][2], describe(kPrecisionTable[i].wgsl16));
  }
}

// describe() reads the numbers, not a stored string: a changed allowance changes the cell.
TEST(PrecisionTable, DescribeFollowsTheNumbers) {
  EXPECT_EQ(describe(precision(Op::division, Format::fp32)), "2.5 ULP for \\|y\\| in [2^-126, 2^126]; else unbounded");
  EXPECT_EQ(describe(precision(Op::exp, Format::fp16)), "(1 + 2\\|x\\|) ULP");
  EXPECT_EQ(describe(precision(Op::log, Format::fp32)), "3 ULP outside [0.5, 2]; absolute error 2^-21 inside");
  Allowance a = precision(Op::inversesqrt, Format::fp32);
  a.ulps = 3;
  EXPECT_EQ(describe(a), "3 ULP");
  EXPECT_EQ(precision(Op::log, Format::fp16).absolute(), 0x1p-7);
  EXPECT_EQ(precision(Op::division, Format::fp16).divisorMax(), 0x1p14);
}

// The interval model takes its allowances from the table: 1/3 in fp32 admits 2.5 ULP.
TEST(PrecisionTable, TheModelUsesIt) {
  const Interval32 third = Interval32(1.0) / Interval32(3.0);
  const double u = quantum(1.0 / 3.0, Format::fp32), k = precision(Op::division, Format::fp32).ulps;
  EXPECT_EQ(third.lo, roundUp(1.0 / 3.0 - k * u, Format::fp32));
  EXPECT_EQ(third.hi, roundDown(1.0 / 3.0 + k * u, Format::fp32));
}

TEST(PrecisionTable, OneWarnTierAndFormatOf) {
  EXPECT_EQ(conformance::kWarnLooseness, warnLooseness(Format::fp32));
  EXPECT_EQ(conformance::kWarnLoosenessFp16, warnLooseness(Format::fp16));
  EXPECT_EQ(conformance::warnLooseness(Format::fp16), warnLooseness(Format::fp16));
  EXPECT_EQ(formatOf(Precision::fp32), Format::fp32);
  EXPECT_EQ(formatOf(Precision::fp16), Format::fp16);
  const Interval32 u = Interval32::unbounded(true);
  EXPECT_TRUE(u.anything() && u.nan);
  EXPECT_FALSE(Interval16::unbounded(false).nan);
}

}  // namespace
}  // namespace brdfgen::ref
