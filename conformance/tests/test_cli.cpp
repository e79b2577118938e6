// The CLI's contract for bad input: one line naming the problem and the fix, exit 2, and
// nothing half-written.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "conformance/judge/judge_lanes.h"
#include "conformance/judge/test_hooks.h"
#include "conformance/tests/cli_runner.h"

namespace brdfgen {
namespace {

using testing::lineCount;
using testing::runCli;

void expectUserError(const std::string& args, const std::string& mentions) {
  const auto r = runCli(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << args << "\n" << r.err;
}

TEST(Cli, UnknownPresetListsThePresets) { expectUserError("emit --preset nope", "presets are: lecture"); }
TEST(Cli, UnknownLanguageListsTheLanguages) {
  expectUserError("emit --preset lecture --lang msl", "glsl, hlsl, wgsl, glsl-es");
}
TEST(Cli, UnknownPrecisionListsThem) { expectUserError("emit --preset lecture --precision fp64", "fp32, fp16"); }
TEST(Cli, UnknownAxisValueListsTheValues) {
  expectUserError("emit --variant ndf=nope,remap=squared", "unknown value 'nope' for axis ndf; accepted:");
}
TEST(Cli, UnknownSubcommandOrOption) { expectUserError("emit --preset lecture --frobnicate", "frobnicate"); }
TEST(Cli, UnknownDeviceNamesTheFix) {
  expectUserError("check --preset lecture --device no-such-gpu", "brdfgen devices");
}
TEST(Cli, UnknownCategoryListsThem) { expectUserError("vectors --category nope", "categories are: random"); }

TEST(Cli, OutputIntoAMissingDirectoryWritesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "brdfgen-no-such-dir";
  std::filesystem::remove_all(dir);
  expectUserError("emit --preset lecture -o " + (dir / "brdf.glsl").string(), "does not exist");
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(Cli, EmitWritesTheFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("brdfgen-emit-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto r = runCli("emit --preset lecture --lang hlsl -o " + (dir / "brdf.hlsl").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(testing::slurp((dir / "brdf.hlsl").string()).find("float3 brdf_direct("), std::string::npos);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(Cli, NoVulkanDriverIsAOneLineErrorNamingThePackage) {
  // Hide every ICD from the loader, as on a machine without mesa-vulkan-drivers.
  const auto r = runCli("check --preset lecture --lang glsl --precision fp32 --vectors 10",
                        "VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("mesa-vulkan-drivers"), std::string::npos) << r.err;
}

// check --timing names how the judge ran: the widest lanes this CPU has, or as BRDFGEN_LANES
// caps them.
TEST(Cli, CheckTimingNamesTheJudgesWidth) {
  const std::string args = "check --preset lecture --lang glsl --precision fp32 --vectors 200 --timing";
  const auto one = runCli(args, "BRDFGEN_LANES=0");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("x the device, one vector at a time), report"), std::string::npos) << one.out;
  const int widest = conformance::judge_lanes::widthsForTest()[0];
  const auto r = runCli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string expected = widest == 8   ? "8 lanes (AVX-512)"
                               : widest == 4 ? "4 lanes (AVX2)"
                                             : "one vector at a time";
  EXPECT_NE(r.out.find("x the device, " + expected + "), report"), std::string::npos) << r.out;
  // the command's own cost before its checks, once
  EXPECT_EQ(r.out.find("timing: vulkan opened in "), 0u) << r.out;
  EXPECT_EQ(r.out.find("timing: vulkan opened in ", 1), std::string::npos) << r.out;
  if (widest == 8) {
    const auto four = runCli(args, "BRDFGEN_LANES=4");
    ASSERT_EQ(four.status, 0) << four.err;
    EXPECT_NE(four.out.find("x the device, 4 lanes (AVX2)), report"), std::string::npos) << four.out;
  }
}

TEST(Cli, SpirvDisassemblyOnRequest) {
  const auto r = runCli("emit --preset lecture --spirv-dis");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("OpEntryPoint GLCompute"), std::string::npos);
}

}  // namespace
}  // namespace brdfgen

namespace brdfgen {
namespace {

TEST(Cli, ListShowsWhatEachPresetClaims) {
  const auto r = testing::runCli("list --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& p : j["presets"]) {
    ASSERT_EQ(p["claims"].size(), 5u) << p["name"];
    const bool reciprocal = p["claims"]["reciprocal"]["claimed"];
    // reciprocal where neither n.v nor the denominator is guarded one-sidedly: gltf, three and
    // gltf-viewer (saturated n.v, a visibility term symmetric in v and l), learnopengl (its
    // + 0.0001 is symmetric) and unity-urp (l.h = v.h); not godot and
    // bevy (n.v >= 1e-4, and bevy's compensation reads n.v), nor babylon (|n.v| + 1e-7)
    const std::string name = p["name"];
    const bool expected = name == "gltf" || name == "three" || name == "gltf-viewer" || name == "learnopengl" ||
                          name == "unity-urp" || name == "unity-urp-mobile";
    EXPECT_EQ(reciprocal, expected) << name << ": reciprocal only where no guard is one-sided";
    EXPECT_FALSE(p["claims"]["reciprocal"]["why"].get<std::string>().empty());
  }
  const auto text = testing::runCli("list");
  EXPECT_NE(text.out.find("claims non-negative reciprocal normalized-d weak-furnace energy-bounded"), std::string::npos)
      << text.out;
}

}  // namespace
}  // namespace brdfgen
