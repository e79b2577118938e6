// CI shards this binary (GTEST_TOTAL_SHARDS / GTEST_SHARD_INDEX). The test runs the
// binary itself (/proc/self/exe) on a small filter, unsharded and as both shards of 2,
// and checks that the shards together cover every test of the unsharded list exactly once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace brdfgen {
// Note: GoogleTest's --gtest_list_tests ignores the sharding variables (1.12 lists every
// test on every shard), so what a shard takes is read from what it runs, via its JSON
// report; the unsharded universe comes from --gtest_list_tests.

namespace {

constexpr const char* kChildVar = "BRDFGEN_SHARDING_CHILD";
// Cheap suites: the probes below, and the interval model's fp16 rounding tests.
constexpr const char* kFilter = "ShardingProbe.*:Fp16Rounding.*";

// A handful of trivial tests, so the filtered run has something to split. They exist only in
// the sharding children (registered when kChildVar is set): a probe that asserts nothing is
// not a test of brdfgen, so the suite's own run neither lists nor counts them.
class ShardingProbe : public testing::Test {
  void TestBody() override {}
};
const bool kProbesRegistered = [] {
  if (!std::getenv(kChildVar)) return false;
  for (const char* name : {"A", "B", "C", "D", "E", "F", "G"})
    testing::RegisterTest("ShardingProbe", name, nullptr, nullptr, __FILE__, __LINE__,
                          []() -> testing::Test* { return new ShardingProbe; });
  return true;
}();

std::string self() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs this binary with `args` in a clean GoogleTest environment (the parent's own shard
// variables, output and filter settings removed), plus `shard` when given.
int runSelf(const std::string& args, const std::string& shardEnv, const std::filesystem::path& out) {
  const std::string cmd =
      "env -u GTEST_TOTAL_SHARDS -u GTEST_SHARD_INDEX -u GTEST_SHARD_STATUS_FILE -u GTEST_OUTPUT "
      "-u GTEST_FILTER -u GTEST_ALSO_RUN_DISABLED_TESTS -u GTEST_REPEAT " +
      std::string(kChildVar) + "=1 " + shardEnv + " '" + self() + "' " + args + " >'" + out.string() + "' 2>&1";
  return std::system(cmd.c_str());
}

std::vector<std::string> parseList(const std::string& text) {
  std::vector<std::string> names;
  std::string suite, line;
  std::stringstream ss(text);
  while (std::getline(ss, line)) {
    if (line.empty() || line.rfind("Running main()", 0) == 0) continue;
    if (line[0] != ' ') {
      suite = line.substr(0, line.find(' '));  // "Suite."  (maybe "  # TypeParam = ...")
      continue;
    }
    std::string test = line.substr(line.find_first_not_of(' '));
    test = test.substr(0, test.find(' '));
    names.push_back(suite + test);
  }
  return names;
}

std::vector<std::string> ranInReport(const std::filesystem::path& json) {
  std::vector<std::string> names;
  const auto report = nlohmann::json::parse(slurp(json));
  for (const auto& suite : report.at("testsuites"))
    for (const auto& t : suite.at("testsuite"))
      if (t.value("result", "") != "SKIPPED" && t.value("status", "") == "RUN")
        names.push_back(suite.at("name").get<std::string>() + "." + t.at("name").get<std::string>());
  return names;
}

TEST(Sharding, TwoShardsTogetherRunEveryTestExactlyOnce) {
  if (std::getenv(kChildVar)) GTEST_SKIP() << "inside a sharding child: no recursion";
  const auto dir = std::filesystem::temp_directory_path() / ("brdfgen_shards_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string filter = std::string("--gtest_filter=") + kFilter;

  ASSERT_EQ(runSelf("--gtest_list_tests " + filter, "", dir / "list.txt"), 0) << slurp(dir / "list.txt");
  const std::vector<std::string> all = parseList(slurp(dir / "list.txt"));
  ASSERT_GE(all.size(), 8u) << slurp(dir / "list.txt");

  std::map<std::string, int> runs;
  std::vector<size_t> perShard;
  for (int shard = 0; shard < 2; ++shard) {
    const auto json = dir / ("shard" + std::to_string(shard) + ".json");
    const auto log = dir / ("shard" + std::to_string(shard) + ".txt");
    const std::string env = "GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=" + std::to_string(shard);
    ASSERT_EQ(runSelf(filter + " --gtest_output=json:" + json.string(), env, log), 0) << slurp(log);
    const auto ran = ranInReport(json);
    perShard.push_back(ran.size());
    for (const auto& name : ran) ++runs[name];
  }
  for (const auto& name : all) EXPECT_EQ(runs[name], 1) << name << " ran on " << runs[name] << " shards of 2";
  for (const auto& [name, n] : runs)
    EXPECT_NE(std::find(all.begin(), all.end(), name), all.end()) << name << " ran but is not in the list";
  EXPECT_EQ(runs.size(), all.size());
  for (size_t n : perShard) EXPECT_GT(n, 0u) << "a shard ran nothing: the split is not a split";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace brdfgen
