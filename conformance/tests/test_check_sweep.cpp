// `check --full` / `--limit N`: every (key, target) checked once, errors counted as
// failures, and the rate and projected full-space time printed.
#include <gtest/gtest.h>

#include "conformance/check/sweep.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/device_test.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

class CheckSweep : public testing::VulkanDeviceTest {};

TEST_F(CheckSweep, RunsEveryKeyAndTargetOnce) {
  conformance::SweepRequest req;
  req.keys = {presetKey("lecture"), presetKey("gltf"), presetKey("filament")};
  req.targets = {{Language::glsl, Precision::fp32}, {Language::hlsl, Precision::fp32}};
  req.selection.randomCount = 50;
  req.jobs = 2;
  size_t calls = 0;
  const auto r = conformance::runSweep(req, *backend_, [&](size_t done, size_t total) {
    ++calls;
    EXPECT_LE(done, total);
  });
  EXPECT_EQ(r.checks, 6u);
  EXPECT_EQ(calls, 6u);
  EXPECT_EQ(r.passed, 6u);
  EXPECT_EQ(r.failed + r.errors, 0u);
  EXPECT_EQ(r.vectors, 6 * vectors::VectorStream(req.selection).total());
  EXPECT_GT(r.checksPerMinute(), 0);
}

TEST_F(CheckSweep, ACheckThatCannotRunIsAFailureWithItsReason) {
  conformance::SweepRequest req;
  req.keys = {presetKey("lecture")};
  req.targets = {{Language::hlsl, Precision::fp32}};
  req.api = conformance::Api::opengl;  // refuses HLSL before anything reaches the device
  req.selection.randomCount = 10;
  const auto r = conformance::runSweep(req, *backend_);
  EXPECT_EQ(r.errors, 1u);
  EXPECT_EQ(r.passed, 0u);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].error.find("GLSL and GLSL ES only"), std::string::npos) << r.failures[0].error;
}

TEST_F(CheckSweep, CliPrintsTheRateAndTheProjectedFullSpaceTime) {
  const auto r = testing::runCli("check --limit 3 --vectors 20 --lang glsl --precision fp32");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("3 keys x 1 targets = 3 checks"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("checks/min"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("projected for the whole key space (" + std::to_string(countValidKeys())), std::string::npos)
      << r.out;
}

TEST(CheckSweepCli, KeySpaceOptionsRefuseAnExplicitKey) {
  const auto r = testing::runCli("check --limit 2 --preset lecture");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("drop --preset"), std::string::npos) << r.err;
  EXPECT_EQ(testing::runCli("check --full --limit 2").status, 2);
  EXPECT_EQ(testing::runCli("check --key-seed 2").status, 2) << "--key-seed needs --limit";
}

}  // namespace
}  // namespace brdfgen
