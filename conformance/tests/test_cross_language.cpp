// Cross-language agreement on the device: for every key of the pairwise covering
// set (every allowed pair of axis values in some key), the GLSL and the HLSL emission run
// over the same vectors, each judged against the reference, in fp32 and fp16. Presets get
// the same in test_preset_suites.cpp, per category and with the OpenGL path as well.
#include <gtest/gtest.h>

#include <ostream>

#include "conformance/check/check.h"
#include "conformance/report/check_report.h"
#include "conformance/tests/device_test.h"
#include "gen/pairwise.h"

namespace brdfgen {
namespace {

struct CrossCase {
  size_t index;  // into pairwiseKeys().keys
  Precision precision;
};

void PrintTo(const CrossCase& c, std::ostream* os) {
  *os << "pairwise key " << c.index << " " << name(c.precision) << " " << pairwiseKeys().keys[c.index].str();
}

// The pairwise set takes seconds of CPU to build over the 755 040 valid keys, and GoogleTest
// instantiates every parameterized suite in every process: CTest runs one process per suite
// (discover_suites.cmake), so only the processes whose filter can select this suite (or no
// filter: listing, a developer's run) build it; the others see it uninstantiated.
bool filterMaySelectThisSuite() {
  const std::string filter = ::testing::GTEST_FLAG(filter);
  return filter == "*" || filter.find("Pairwise") != std::string::npos;
}

std::vector<CrossCase> crossCases() {
  std::vector<CrossCase> out;
  if (!filterMaySelectThisSuite()) return out;
  for (size_t i = 0; i < pairwiseKeys().keys.size(); ++i)
    for (Precision p : {Precision::fp32, Precision::fp16}) out.push_back({i, p});
  return out;
}

std::string crossName(const ::testing::TestParamInfo<CrossCase>& info) {
  return "pairwise" + std::to_string(info.param.index) + "_" + std::string(name(info.param.precision));
}

class PairwiseCrossLanguage : public testing::SharedVulkanDeviceTest<::testing::TestWithParam<CrossCase>> {};

TEST_P(PairwiseCrossLanguage, GlslAndHlslBothMatchTheReference) {
  const CrossCase& c = GetParam();
  if (c.precision == Precision::fp16 && !backend_->device().shaderFloat16)
    GTEST_SKIP() << backend_->device().name << " has no shaderFloat16";
  std::vector<conformance::CheckRequest> requests(2);
  for (size_t l = 0; l < 2; ++l) {
    auto& r = requests[l];
    r.key = pairwiseKeys().keys[c.index];
    r.label = "pairwise" + std::to_string(c.index);
    r.lang = l == 0 ? Language::glsl : Language::hlsl;
    r.precision = c.precision;
    r.selection.randomCount = 2000;  // every stiff category in full, and a random sample
  }
  const auto cross = conformance::runCross(requests, {backend_, backend_});
  ASSERT_EQ(cross.paths.size(), 2u);
  for (const auto& path : cross.paths) {
    EXPECT_GT(path.total.vectors, 2000u);
    EXPECT_TRUE(path.passed()) << path.lang << " " << path.precision << " " << path.key << "\n"
                               << conformance::formatCheckTable(path) << conformance::formatFailures(path);
  }
  // Both inside their intervals bounds how far apart they may land; record how far they did.
  RecordProperty("max_glsl_hlsl_ulps", std::to_string(cross.maxDisagreementUlps.back().second));
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PairwiseCrossLanguage);
INSTANTIATE_TEST_SUITE_P(Keys, PairwiseCrossLanguage, ::testing::ValuesIn(crossCases()), crossName);

}  // namespace
}  // namespace brdfgen
