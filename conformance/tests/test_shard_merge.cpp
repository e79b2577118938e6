// `check --full/--limit --shard I/N` splits the keys, `brdfgen
// merge` combines the shards' --json files into what one unsharded run writes, key for key;
// `--pipeline-cache DIR` keeps pipelines between runs and the projection says cold or warm.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/shard.h"
#include "conformance/tests/cli_runner.h"
#include "model/error.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("brdfgen_shard_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(testing::slurp(p.string())); }

TEST(ShardSpec, ParsesIOverNAndRefusesEverythingElse) {
  const cli::Shard s = cli::parseShard("2/4");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(cli::parseShard("0/1").count, 1u);
  for (const char* bad : {"", "x", "4/4", "5/4", "1/0", "0/0", "-1/4", "1/", "/4", "1/4/2", " 1/4", "1/4 ", "+1/4",
                          "1.0/4", "99999999999999999999/4"})
    EXPECT_THROW(cli::parseShard(bad), UserError) << "'" << bad << "'";
}

TEST(ShardSpec, TheShardsOfAListAreDisjointAndTogetherTheList) {
  std::vector<VariantKey> keys;
  for (size_t i = 0; i < 23; ++i) keys.push_back(validKeyAt(i));
  std::vector<std::string> seen;
  for (size_t i = 0; i < 4; ++i)
    for (const auto& k : cli::shardKeys(keys, {i, 4})) seen.push_back(k.str());
  std::vector<std::string> all;
  for (const auto& k : keys) all.push_back(k.str());
  std::sort(seen.begin(), seen.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(seen, all);
  EXPECT_EQ(cli::shardKeys(keys, {0, 4}).size(), 6u);  // 23 = 6 + 6 + 6 + 5
  EXPECT_EQ(cli::shardKeys(keys, {3, 4}).size(), 5u);
  EXPECT_THROW(cli::shardKeys(keys, {0, 24}), UserError) << "more shards than keys: one would be empty";
}

TEST(ShardCli, BadShardsAreOneLineErrorsBeforeAnyWork) {
  for (const char* bad : {"x", "4/4", "1/0", "-1/4", "1/"}) {
    const auto r = testing::runCli(std::string("check --limit 4 --shard '") + bad + "'");
    EXPECT_EQ(r.status, 2) << bad << r.err;
    EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "nothing ran";
  }
  EXPECT_EQ(testing::runCli("check --preset lecture --shard 0/2").status, 2) << "--shard needs --full/--limit";
  EXPECT_EQ(testing::runCli("compile --shard 0/2").status, 2) << "--shard needs --full/--limit";
  EXPECT_EQ(testing::runCli("check --limit 3 --shard 0/4").status, 2) << "more shards than keys";
}

// Four processes at once, each one shard of `check --limit K --key-seed 1`, merged: the
// result equals one unsharded run's, key for key and target for target.
void fourShardsMergeToTheUnshardedRun(size_t keys, const std::string& name) {
  const fs::path dir = scratchDir(name);
  const std::string base = "check --limit " + std::to_string(keys) +
                           " --key-seed 1 --vectors 10 --category roughness-zero --category grazing"
                           " --lang glsl --precision fp32 --lang hlsl";
  const auto whole = testing::runCli(base + " --json " + (dir / "whole.json").string());
  ASSERT_EQ(whole.status, 0) << whole.out << whole.err;
  std::string shards;
  for (int i = 0; i < 4; ++i)
    shards += "'" + testing::cliPath() + "' " + base + " --shard " + std::to_string(i) + "/4 --json " +
              (dir / ("shard" + std::to_string(i) + ".json")).string() + " >" +
              (dir / ("out" + std::to_string(i))).string() + " 2>&1 & ";
  ASSERT_EQ(std::system(("bash -c \"" + shards + "wait\"").c_str()), 0);
  for (int i = 0; i < 4; ++i) {
    const std::string out = testing::slurp((dir / ("out" + std::to_string(i))).string());
    EXPECT_NE(out.find("check: shard " + std::to_string(i) + "/4: "), std::string::npos) << out;
    EXPECT_NE(out.find("per shard of 4"), std::string::npos) << out;
  }
  // in any order: merge puts the results in key order
  const auto merged = testing::runCli("merge " + (dir / "shard2.json").string() + " " + (dir / "shard0.json").string() +
                                      " " + (dir / "shard3.json").string() + " " + (dir / "shard1.json").string() +
                                      " -o " + (dir / "all.json").string());
  ASSERT_EQ(merged.status, 0) << merged.out << merged.err;
  const auto a = readJson(dir / "all.json"), w = readJson(dir / "whole.json");
  ASSERT_EQ(a["results"].size(), keys * 2);
  EXPECT_EQ(a["results"], w["results"]);
  for (const char* field : {"checks", "passed", "failed", "errors", "vectors", "keys", "key_space", "selection",
                            "vector_selection", "target_list", "brdfgen_version", "failures"})
    EXPECT_EQ(a[field], w[field]) << field;
  EXPECT_EQ(a["shard"]["count"], 4);
  EXPECT_EQ(a["partial"], false);
  // each shard has its share only
  for (int i = 0; i < 4; ++i) {
    const auto s = readJson(dir / ("shard" + std::to_string(i) + ".json"));
    EXPECT_EQ(s["shard"]["index"], i);
    for (size_t r = 0; r < s["results"].size(); ++r)
      EXPECT_EQ(s["results"][r], w["results"][((r / 2) * 4 + i) * 2 + r % 2]);
  }
  fs::remove_all(dir);
}

TEST(ShardMerge, FourShardsOf24KeysMergeToTheUnshardedRunKeyForKey) { fourShardsMergeToTheUnshardedRun(24, "24"); }

// The full size; behind -DBRDFGEN_FULL_CHECK (ctest -L full): ~4x the time of the above.
TEST(ShardMerge, DISABLED_FourShardsOf200KeysMergeToTheUnshardedRunKeyForKey) {
  fourShardsMergeToTheUnshardedRun(200, "200");
}

// Shards of different runs, missing or doubled shards, and files that are not shards:
// one line, exit 2, nothing written.
TEST(ShardMerge, RefusesShardsOfDifferentRunsAndReportsMissingOrDoubledOnes) {
  const fs::path dir = scratchDir("refuse");
  const std::string base = "check --limit 6 --vectors 0 --category roughness-zero --lang glsl --precision fp32";
  auto shard = [&](const std::string& extra, const std::string& file) {
    const auto r = testing::runCli(base + " " + extra + " --json " + (dir / file).string());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
  };
  shard("--key-seed 1 --shard 0/3", "a0.json");
  shard("--key-seed 1 --shard 1/3", "a1.json");
  shard("--key-seed 1 --shard 2/3", "a2.json");
  shard("--key-seed 2 --shard 2/3", "b2.json");  // another key seed
  shard("--key-seed 1 --shard 1/2", "c1.json");  // another split
  const std::string out = (dir / "all.json").string();
  auto merge = [&](const std::string& files) { return testing::runCli("merge " + files + " -o " + out); };
  const std::string a0 = (dir / "a0.json").string(), a1 = (dir / "a1.json").string(), a2 = (dir / "a2.json").string();
  struct Case {
    std::string files, says;
  };
  nlohmann::json v = readJson(a2);
  v["brdfgen_version"] = "0.0.1";
  std::ofstream(dir / "v2.json") << v.dump();
  nlohmann::json cut = readJson(a2);
  cut["results"].erase(cut["results"].begin());
  std::ofstream(dir / "cut2.json") << cut.dump();
  std::ofstream(dir / "junk.json") << "{\"x\": 1}";
  const std::vector<Case> cases = {
      {a0 + " " + a1 + " " + (dir / "b2.json").string(), "different key selection"},
      {a0 + " " + a1 + " " + (dir / "c1.json").string(), "shard 0/3 vs shard 1/2"},
      {a0 + " " + a1 + " " + (dir / "v2.json").string(), "different brdfgen version"},
      {a0 + " " + a1 + " " + (dir / "cut2.json").string(), "results"},
      {a0 + " " + a1, "1 of 3 shards missing: 2/3"},
      {a0 + " " + a1 + " " + a1 + " " + a2, "shard 1/3 is given twice"},
      {(dir / "junk.json").string(), "not a brdfgen results file"},
      {(dir / "none.json").string(), "cannot read"},
  };
  for (const auto& c : cases) {
    const auto r = merge(c.files);
    EXPECT_EQ(r.status, 2) << c.files << r.out << r.err;
    EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.says << " in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.files;
  }
  const auto partial = testing::runCli("merge --allow-partial " + a0 + " " + a1 + " -o " + out);
  EXPECT_EQ(partial.status, 0) << partial.out << partial.err;
  EXPECT_NE(partial.err.find("without shards 2/3"), std::string::npos) << partial.err;
  const auto p = readJson(out);
  EXPECT_EQ(p["partial"], true);
  EXPECT_EQ(p["missing_shards"], nlohmann::json::array({"2/3"}));
  EXPECT_EQ(p["checks"], 4);
  const auto whole = testing::runCli("merge " + a0 + " " + a1 + " " + a2 + " -o " + out);
  EXPECT_EQ(whole.status, 0) << whole.out << whole.err;
  EXPECT_EQ(readJson(out)["checks"], 6);
  fs::remove_all(dir);
}

// A failing check in one shard fails the merge (exit 1), as it fails check.
TEST(ShardMerge, AFailingCheckInAShardFailsTheMerge) {
  const fs::path dir = scratchDir("fail");
  const std::string base = "check --limit 4 --vectors 0 --category roughness-zero --lang glsl --precision fp32";
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(testing::runCli(base + " --shard " + std::to_string(i) + "/2 --json " +
                              (dir / ("s" + std::to_string(i) + ".json")).string())
                  .status,
              0);
  nlohmann::json s = readJson(dir / "s1.json");
  // As a run whose first check failed would have written it: its counts and digest agree.
  s["results"][0]["status"] = "fail";
  s["results"][0]["fail"] = 3;
  s["results"][0]["pass"] = s["results"][0]["pass"].get<uint64_t>() - 3;
  s["passed"] = s["passed"].get<uint64_t>() - 1;
  s["failed"] = s["failed"].get<uint64_t>() + 1;
  cli::sealResults(s);
  std::ofstream(dir / "s1.json") << s.dump();
  const auto r = testing::runCli("merge " + (dir / "s0.json").string() + " " + (dir / "s1.json").string() + " -o " +
                                 (dir / "all.json").string());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL glsl fp32 " + s["results"][0]["key"].get<std::string>() + ": 3 of"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 failed"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(ShardMerge, CompileShardsMergeToo) {
  const fs::path dir = scratchDir("compile");
  const std::string base = "compile --limit 6 --seed 3 --lang glsl --precision fp32";
  ASSERT_EQ(testing::runCli(base + " --json " + (dir / "whole.json").string()).status, 0);
  for (int i = 0; i < 2; ++i) {
    const auto r = testing::runCli(base + " --shard " + std::to_string(i) + "/2 --json " +
                                   (dir / ("s" + std::to_string(i) + ".json")).string());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("shard " + std::to_string(i) + "/2: 3 of 6"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("same cold or warm"), std::string::npos) << r.out;
  }
  const auto m = testing::runCli("merge " + (dir / "s1.json").string() + " " + (dir / "s0.json").string() + " -o " +
                                 (dir / "all.json").string());
  ASSERT_EQ(m.status, 0) << m.out << m.err;
  EXPECT_EQ(readJson(dir / "all.json")["results"], readJson(dir / "whole.json")["results"]);
  fs::remove_all(dir);
}

// `check --limit N --key-seed 1` in an empty --pipeline-cache DIR, then again in the same
// one: the first run's pipelines are cold, the second's warm, and each says so next to the
// projection that applies; both projections are printed, and they differ.
TEST(PipelineCacheCli, AnEmptyAndAWarmCachePrintDifferentCorrectlyLabelledProjections) {
  const fs::path dir = scratchDir("cache");
  const std::string args =
      "check --limit 5 --key-seed 1 --vectors 10 --category roughness-zero --category grazing "
      "--lang glsl --precision fp32 --pipeline-cache " +
      (dir / "c").string();
  auto projections = [](const std::string& out) {
    std::string lines;
    for (const char* which : {"cold pipelines", "warm pipelines"}) {
      const size_t at = out.find(which);
      if (at == std::string::npos) return std::string();
      lines += out.substr(at, out.find('\n', at) - at) + "\n";
    }
    return lines;
  };
  const auto cold = testing::runCli(args);
  ASSERT_EQ(cold.status, 0) << cold.out << cold.err;
  EXPECT_NE(cold.out.find("pipelines: this run's were cold: 0 of 5 checks"), std::string::npos) << cold.out;
  const std::string coldLines = projections(cold.out);
  ASSERT_FALSE(coldLines.empty()) << cold.out;
  EXPECT_NE(coldLines.find("cold pipelines (an empty cache, e.g. a fresh CI machine): "), std::string::npos);
  EXPECT_NE(cold.out.find("fresh CI machine): "), std::string::npos);
  EXPECT_NE(coldLines.substr(0, coldLines.find('\n')).find("<- this run"), std::string::npos) << coldLines;
  EXPECT_EQ(coldLines.substr(coldLines.find('\n') + 1).find("<- this run"), std::string::npos) << coldLines;
  EXPECT_TRUE(fs::exists(dir / "c" / "mesa")) << "Mesa's cache lives in DIR/mesa";

  const auto warm = testing::runCli(args);
  ASSERT_EQ(warm.status, 0) << warm.out << warm.err;
  EXPECT_NE(warm.out.find("pipelines: this run's were warm: 5 of 5 checks"), std::string::npos) << warm.out;
  const std::string warmLines = projections(warm.out);
  EXPECT_EQ(warmLines.substr(0, warmLines.find('\n')).find("<- this run"), std::string::npos) << warmLines;
  EXPECT_NE(warmLines.substr(warmLines.find('\n') + 1).find("<- this run"), std::string::npos) << warmLines;
  EXPECT_NE(coldLines, warmLines);

  // brdfgen's own VkPipelineCache file: a corrupt or another device's is ignored with a note
  fs::path cacheFile;
  for (const auto& e : fs::directory_iterator(dir / "c"))
    if (e.path().filename().string().rfind("vk-pipeline-cache-", 0) == 0) cacheFile = e.path();
  ASSERT_FALSE(cacheFile.empty()) << "the VkPipelineCache file is written to DIR";
  const std::string good = testing::slurp(cacheFile.string());
  ASSERT_GE(good.size(), 32u);
  const std::string quick =
      "check --limit 1 --vectors 0 --category roughness-zero --lang glsl --precision fp32 "
      "--pipeline-cache " +
      (dir / "c").string();
  std::ofstream(cacheFile, std::ios::binary | std::ios::trunc) << "garbage";
  auto r = testing::runCli(quick);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("note: ignoring pipeline cache"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shorter than a cache header"), std::string::npos) << r.err;
  std::string foreign = good;
  foreign[12] = static_cast<char>(foreign[12] ^ 0x5a);  // deviceID
  std::ofstream(cacheFile, std::ios::binary | std::ios::trunc) << foreign;
  r = testing::runCli(quick);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("it is device"), std::string::npos) << r.err;
  EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  EXPECT_EQ(testing::slurp(cacheFile.string()).substr(0, 32), good.substr(0, 32))
      << "rewritten with this device's header";
  EXPECT_EQ(testing::runCli("check --preset lecture --pipeline-cache " + dir.string()).status, 2)
      << "--pipeline-cache goes with --full/--limit";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace brdfgen
