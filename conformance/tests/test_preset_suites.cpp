// Every preset through every path (GLSL and HLSL through glslang on Vulkan, GLSL through
// the GL driver), both precisions, judged per vector category. One GoogleTest case per
// preset x path x precision x category, so CI reports name exactly what broke; the device
// run behind them happens once per preset x path x precision and is shared.
#include <gtest/gtest.h>

#include <map>
#include <mutex>

#include "conformance/backends/select.h"
#include "conformance/check/check.h"
#include "conformance/report/check_report.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

struct Path {
  std::string backend;
  Language lang;
  std::string id;  // for test names
};

const std::vector<Path>& paths() {
  static const std::vector<Path> p = {{"vulkan", Language::glsl, "glsl_vulkan"},
                                      {"vulkan", Language::hlsl, "hlsl_vulkan"},
                                      {"opengl", Language::glsl, "glsl_opengl"}};
  return p;
}

struct Case {
  std::string preset;
  size_t path;
  Precision precision;
  std::string category;
};

// Readable in --gtest_list_tests and failure messages (instead of the bytes of the struct).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.preset << " " << paths()[c.path].id << " " << name(c.precision) << " " << c.category;
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.preset + "_" + paths()[info.param.path].id + "_" +
                  std::string(name(info.param.precision)) + "_" + info.param.category;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

std::vector<Case> allCases() {
  std::vector<Case> out;
  for (const auto& preset : presets())
    for (size_t p = 0; p < paths().size(); ++p)
      for (Precision prec : {Precision::fp32, Precision::fp16})
        for (const auto& cat : vectors::categories())
          out.push_back({std::string(preset.name), p, prec, std::string(cat.name)});
  return out;
}

// Backends and results, opened and computed once per process (and per shard).
struct Shared {
  std::mutex mutex;
  std::map<std::string, std::unique_ptr<backends::Backend>> backends;
  std::map<std::string, std::string> unavailable;
  std::map<std::string, conformance::CheckResult> results;
};
Shared& shared() {
  static Shared s;
  return s;
}

// The check result of one run, or the reason it cannot run here.
const conformance::CheckResult* resultFor(const Case& c, std::string& skipReason) {
  Shared& s = shared();
  std::lock_guard lock(s.mutex);
  const Path& path = paths()[c.path];
  if (!s.backends.count(path.backend) && !s.unavailable.count(path.backend)) {
    try {
      s.backends[path.backend] = backends::openBackend(path.backend, "");
    } catch (const UserError& e) {
      s.unavailable[path.backend] = e.what();
    }
  }
  if (s.unavailable.count(path.backend)) {
    skipReason = path.backend + " backend unavailable: " + s.unavailable[path.backend];
    return nullptr;
  }
  auto& backend = *s.backends[path.backend];
  if (path.backend == "opengl" && c.precision == Precision::fp16) {
    skipReason = "the opengl backend runs fp32 only: core GLSL has no 16-bit arithmetic";
    return nullptr;
  }
  if (c.precision == Precision::fp16 && !backend.device().shaderFloat16) {
    skipReason = backend.device().name + " has no shaderFloat16";
    return nullptr;
  }
  const std::string id = c.preset + "/" + path.id + "/" + std::string(name(c.precision));
  auto it = s.results.find(id);
  if (it == s.results.end()) {
    conformance::CheckRequest req;
    req.key = presetKey(c.preset);
    req.label = c.preset;
    req.lang = path.lang;
    req.precision = c.precision;
    req.api = conformance::apiOf(path.backend);
    req.selection.randomCount = 20000;  // the CLI default is 100000; the suite runs 3 paths x 2 precisions
    // the presets are held to the full interval on stress vectors too (huge, unnormalized):
    // their own includes must conform there, whatever a user's include may do
    req.strictDomain = true;
    it = s.results.emplace(id, conformance::runCheck(req, backend)).first;
  }
  return &it->second;
}

class PresetSuite : public ::testing::TestWithParam<Case> {};

TEST_P(PresetSuite, CategoryPassesOnDevice) {
  std::string skip;
  const auto* result = resultFor(GetParam(), skip);
  if (!result) GTEST_SKIP() << skip;
  const conformance::CategoryTally *tally = nullptr, *stress = nullptr;
  for (const auto& t : result->categories)
    if (t.category == GetParam().category) tally = &t;
  for (const auto& t : result->stressCategories)
    if (t.category == GetParam().category) stress = &t;
  ASSERT_NE(tally, nullptr);
  ASSERT_NE(stress, nullptr);
  EXPECT_GT(tally->vectors + stress->vectors, 0u);
  EXPECT_EQ(tally->fail + stress->fail, 0u)
      << result->device.name << "\n"
      << conformance::formatCheckTable(*result) << conformance::formatFailures(*result);
  RecordProperty("vectors", std::to_string(tally->vectors));
  RecordProperty("warn", std::to_string(tally->warn));
  RecordProperty("model_non_finite", std::to_string(tally->modelNonFinite));
  RecordProperty("max_ulp", std::to_string(tally->maxUlpError));
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetSuite, ::testing::ValuesIn(allCases()), caseName);

}  // namespace
}  // namespace brdfgen
