// The Vulkan backend on whatever device openVulkan("") picks (lavapipe where installed).
// Kernels are compiled here with glslang so the tests depend on nothing but the backend.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "conformance/backends/vulkan/vk_core.h"
#include "conformance/backends/vulkan_backend.h"
#include "model/error.h"

namespace brdfgen::backends {
namespace {

std::vector<uint32_t> compileCompute(const std::string& source) {
  static const bool initialised = glslang::InitializeProcess();
  if (!initialised) throw std::runtime_error("glslang::InitializeProcess failed");
  glslang::TShader shader(EShLangCompute);
  const char* text = source.c_str();
  shader.setStrings(&text, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, false, messages))
    throw std::runtime_error(std::string("glslang: ") + shader.getInfoLog());
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) throw std::runtime_error(std::string("glslang: ") + program.getInfoLog());
  std::vector<uint32_t> spirv;
  glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), spirv);
  return spirv;
}

// The backend.h ABI; PUSH and BODY are filled in per kernel.
std::string kernelSource(uint32_t localSize, const std::string& push, const std::string& body,
                         const std::string& extensions = "") {
  return "#version 450\n" + extensions + "layout(local_size_x = " + std::to_string(localSize) +
         ") in;\n"
         "layout(std430, set = 0, binding = 0) readonly buffer In { float data[]; } inputs;\n"
         "layout(std430, set = 0, binding = 1) writeonly buffer Out { float data[]; } outputs;\n"
         "layout(push_constant) uniform Push { " +
         push +
         " } pc;\n"
         "void main() {\n" +
         body + "\n}\n";
}

const std::string kWithBase = "uint count; uint seed; uint base;";
const std::string kNoBase = "uint count; uint seed;";

// out[i] = in[i] * 2 + seed
std::string doubling(uint32_t localSize, const std::string& push = kWithBase) {
  const std::string index = push == kWithBase ? "gl_GlobalInvocationID.x + pc.base" : "gl_GlobalInvocationID.x";
  return kernelSource(localSize, push,
                      "  uint i = " + index +
                          ";\n"
                          "  if (i >= pc.count) return;\n"
                          "  outputs.data[i] = inputs.data[i] * 2.0 + float(pc.seed);");
}

KernelSource kernel(const std::string& glsl, uint32_t localSize, const std::string& label, bool fp16 = false) {
  KernelSource k;
  k.spirv = compileCompute(glsl);
  k.localSizeX = localSize;
  k.usesFloat16 = fp16;
  k.label = label;
  return k;
}

class VulkanBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      backend_ = openVulkan("");
    } catch (const UserError& e) {
      GTEST_SKIP() << "no usable Vulkan device: " << e.what();
    }
  }

  // Runs the doubling kernel and checks every output exactly.
  void expectDoubling(Program& program, uint32_t count, uint32_t seed) {
    std::vector<float> in(count), out(count, -1.0f);
    for (uint32_t i = 0; i < count; ++i) in[i] = float(i) * 0.5f;
    const double ns = program.run(in, out, count, seed);
    EXPECT_NE(ns, 0.0);
    uint32_t wrong = 0;
    for (uint32_t i = 0; i < count; ++i)
      if (out[i] != float(i) + float(seed) && wrong++ < 5)
        ADD_FAILURE() << "out[" << i << "] = " << out[i] << ", want " << float(i) + float(seed);
    EXPECT_EQ(wrong, 0u) << "count " << count;
  }

  std::unique_ptr<Backend> backend_;
};

TEST(VulkanDevices, ListsLavapipe) {
  std::vector<DeviceInfo> devices;
  try {
    devices = listVulkanDevices();
  } catch (const UserError& e) {
    GTEST_SKIP() << e.what();
  }
  if (devices.empty()) GTEST_SKIP() << "the Vulkan loader sees no device";
  const DeviceInfo* lavapipe = nullptr;
  for (size_t i = 0; i < devices.size(); ++i) {
    EXPECT_EQ(devices[i].backend, "vulkan");
    EXPECT_EQ(devices[i].index, i);
    EXPECT_FALSE(devices[i].name.empty());
    EXPECT_FALSE(devices[i].type.empty());
    EXPECT_EQ(std::count(devices[i].apiVersion.begin(), devices[i].apiVersion.end(), '.'), 2) << devices[i].apiVersion;
    if (devices[i].driver == "llvmpipe") lavapipe = &devices[i];
  }
  if (!lavapipe) GTEST_SKIP() << "lavapipe (mesa-vulkan-drivers) is not installed";
  EXPECT_NE(lavapipe->name.find("llvmpipe"), std::string::npos) << lavapipe->name;
  EXPECT_EQ(lavapipe->type, "cpu");
  EXPECT_NE(lavapipe->driverInfo.find("Mesa"), std::string::npos) << lavapipe->driverInfo;
}

TEST_F(VulkanBackendTest, DefaultPicksLavapipe) {
  bool haveLavapipe = false;
  for (const DeviceInfo& d : listVulkanDevices()) haveLavapipe |= d.driver == "llvmpipe";
  if (!haveLavapipe) GTEST_SKIP() << "lavapipe is not installed; the default is device 0";
  EXPECT_EQ(backend_->device().driver, "llvmpipe");
  EXPECT_EQ(openVulkan("LLVMpipe")->device().driver, "llvmpipe");  // substring, any case
  const uint32_t index = backend_->device().index;
  EXPECT_EQ(openVulkan(std::to_string(index))->device().name, backend_->device().name);
}

TEST_F(VulkanBackendTest, UnknownSelectorIsOneLineUserError) {
  for (const std::string selector : {"nope", "9999", "99999999999999999999"}) {
    try {
      openVulkan(selector);
      ADD_FAILURE() << "openVulkan('" << selector << "') did not throw";
    } catch (const UserError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_NE(what.find(selector), std::string::npos) << what;
      EXPECT_NE(what.find("brdfgen devices"), std::string::npos) << what;
    }
  }
}

TEST_F(VulkanBackendTest, ExactResultsAndBufferGrowth) {
  auto program = backend_->load(kernel(doubling(64), 64, "doubling"));
  expectDoubling(*program, 1000, 7);    // not a multiple of 64
  expectDoubling(*program, 100003, 3);  // grows both buffers
  expectDoubling(*program, 1000, 11);   // shrinking reuses them
}

TEST_F(VulkanBackendTest, SplitsDispatchesPastTheGroupLimit) {
  // Local size 1 makes the group count equal to the count: 200000 groups is more than
  // lavapipe's (and the spec minimum) 65535, so this runs as several dispatches.
  auto program = backend_->load(kernel(doubling(1), 1, "doubling-ls1"));
  expectDoubling(*program, 200000, 5);
}

TEST_F(VulkanBackendTest, KernelWithoutBaseIsRefusedWhenSplitting) {
  auto program = backend_->load(kernel(doubling(1, kNoBase), 1, "no-base"));
  expectDoubling(*program, 1000, 1);  // one dispatch: fine without base
  std::vector<float> in(200000), out(200000);
  try {
    program->run(in, out, 200000, 0);
    // A device with a larger group limit needs no split; then the results must be right.
    expectDoubling(*program, 200000, 2);
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("no-base"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("base"), std::string::npos) << e.what();
  }
}

TEST_F(VulkanBackendTest, Fp16ArithmeticIsReally16Bit) {
  if (!backend_->device().shaderFloat16)
    GTEST_SKIP() << "device '" << backend_->device().name << "' reports no shaderFloat16";
  // Inputs come from the buffer so the compiler cannot fold the sums in fp32.
  const std::string glsl = kernelSource(1, kNoBase,
                                        "  if (gl_GlobalInvocationID.x != 0) return;\n"
                                        "  float16_t one = float16_t(inputs.data[0]);\n"
                                        "  float16_t quarterUlp = float16_t(inputs.data[1]);\n"
                                        "  outputs.data[0] = float(one + quarterUlp);\n"
                                        "  outputs.data[1] = float(float16_t(inputs.data[2]));\n"
                                        "  outputs.data[2] = inputs.data[0] + inputs.data[1];",
                                        "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n");
  auto program = backend_->load(kernel(glsl, 1, "fp16", /*fp16=*/true));
  const std::vector<float> in = {1.0f, 1.0f / 4096.0f, 0.1f};
  std::vector<float> out(3, -1.0f);
  program->run(in, out, 1);
  EXPECT_EQ(out[0], 1.0f) << "1 + 2^-12 must round to 1 in fp16 (ulp 2^-10)";
  EXPECT_EQ(out[1], 0.0999755859375f) << "0.1 rounded to fp16";
  EXPECT_EQ(out[2], 1.0f + 1.0f / 4096.0f) << "the fp32 control sum";
}

TEST_F(VulkanBackendTest, TimeReturnsOnePositiveValuePerRepeat) {
  const std::string glsl = kernelSource(64, kWithBase,
                                        "  uint i = gl_GlobalInvocationID.x + pc.base;\n"
                                        "  if (i >= pc.count) return;\n"
                                        "  uint h = i ^ pc.seed;\n"
                                        "  for (int k = 0; k < 64; ++k) h = h * 1664525u + 1013904223u;\n"
                                        "  outputs.data[i] = float(h & 0xffffu);");
  auto program = backend_->load(kernel(glsl, 64, "hash"));
  std::vector<float> out(1 << 16);
  if (program->run({}, out, 1 << 16, 1) < 0) GTEST_SKIP() << "the device cannot write timestamps";
  const std::vector<double> ns = program->time(1 << 16, 1 << 16, 5, 1);
  ASSERT_EQ(ns.size(), 5u);
  for (double t : ns) EXPECT_GT(t, 0.0);
  EXPECT_TRUE(program->time(1 << 16, 1 << 16, 0, 1).empty());
}

TEST_F(VulkanBackendTest, LoadErrorsNameTheKernel) {
  KernelSource garbage;
  garbage.spirv = {1, 2, 3, 4, 5, 6};
  garbage.label = "garbage-kernel";
  try {
    backend_->load(garbage);
    ADD_FAILURE() << "garbage SPIR-V loaded";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage-kernel"), std::string::npos) << e.what();
  }
  KernelSource mismatched = kernel(doubling(64), 64, "mismatched");
  mismatched.localSizeX = 32;
  try {
    backend_->load(mismatched);
    ADD_FAILURE() << "a local size mismatch loaded";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("mismatched"), std::string::npos) << e.what();
  }
}

// Points XDG_CACHE_HOME at a fresh folder for one test and puts everything back after.
class ScopedCacheHome {
 public:
  ScopedCacheHome()
      : dir_(std::filesystem::temp_directory_path() / ("brdfgen-vk-cache-test-" + std::to_string(getpid()))) {
    if (const char* old = std::getenv("XDG_CACHE_HOME")) old_ = old;
    std::filesystem::remove_all(dir_);
    setenv("XDG_CACHE_HOME", dir_.c_str(), 1);
  }
  ~ScopedCacheHome() {
    if (old_)
      setenv("XDG_CACHE_HOME", old_->c_str(), 1);
    else
      unsetenv("XDG_CACHE_HOME");
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::vector<std::filesystem::path> files() const {
    std::vector<std::filesystem::path> found;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir_ / "brdfgen", ec)) found.push_back(entry.path());
    return found;
  }

 private:
  std::filesystem::path dir_;
  std::optional<std::string> old_;
};

TEST_F(VulkanBackendTest, PipelineCacheIsSavedAndSurvivesGarbage) {
  ScopedCacheHome home;
  {
    auto backend = openVulkan("");
    backend->load(kernel(doubling(64), 64, "cached"));
  }
  const auto files = home.files();
  ASSERT_EQ(files.size(), 1u) << "exactly the cache file, no temp file left behind";
  EXPECT_EQ(files[0].filename().string().rfind("vk-pipeline-cache-", 0), 0u) << files[0];
  EXPECT_EQ(files[0].extension(), ".bin");
  EXPECT_GE(std::filesystem::file_size(files[0]), 32u);  // at least the header

  {
    auto backend = openVulkan("");  // loads the file
    auto program = backend->load(kernel(doubling(64), 64, "cached"));
    expectDoubling(*program, 1000, 1);
  }
  std::ofstream(files[0], std::ios::binary | std::ios::trunc) << "not a pipeline cache";
  auto backend = openVulkan("");
  auto program = backend->load(kernel(doubling(64), 64, "cached"));
  expectDoubling(*program, 1000, 2);
}

TEST_F(VulkanBackendTest, ProgramOutlivesBackend) {
  auto program = backend_->load(kernel(doubling(64), 64, "orphan"));
  backend_.reset();
  expectDoubling(*program, 5000, 4);
}

// The child of ALostDeviceFailsThisRunAndEveryLaterOne: 0 when every step held, else the
// step that failed (its reason on stderr).
int runLostDeviceChild() {
  auto backend = openVulkan("");
  auto program = backend->load(kernel(doubling(64), 64, "lost-kernel"));
  std::vector<float> in(100, 1.0f), out(100);
  program->run(in, out, 100, 0);
  if (out[99] != 2.0f) {
    std::fprintf(stderr, "the kernel did not run before the loss\n");
    return 2;
  }
  try {
    vk::check(VK_ERROR_DEVICE_LOST, "vkWaitForFences", "lost-kernel");
    std::fprintf(stderr, "VK_ERROR_DEVICE_LOST was not a failure\n");
    return 3;
  } catch (const DeviceFailure& e) {
    const std::string want =
        "device lost (VK_ERROR_DEVICE_LOST from vkWaitForFences) running kernel 'lost-kernel'; the run failed";
    if (e.what() != want) {
      std::fprintf(stderr, "message: %s\n", e.what());
      return 4;
    }
  }
  try {
    program->run(in, out, 100, 0);
    std::fprintf(stderr, "a run on the lost device went ahead\n");
    return 5;
  } catch (const DeviceFailure& e) {
    if (std::string(e.what()).find("was lost; the run of kernel 'lost-kernel' failed") == std::string::npos) {
      std::fprintf(stderr, "later run's message: %s\n", e.what());
      return 6;
    }
  }
  return 0;
}

// VK_ERROR_DEVICE_LOST (which lavapipe never returns, so the result is fed in where every
// Vulkan call's result goes, vk::check): this run fails with DeviceFailure naming the call and
// the kernel (a failed check, exit 1, as the watchdog's timeout in test_hardening.cpp), the
// device is abandoned, and every later run on it fails at once instead of touching it. In a
// child process of its own ("threadsafe" death test: a re-executed binary), since an
// abandoned device stays abandoned for the rest of the process.
TEST(VulkanDeviceLostDeathTest, ALostDeviceFailsThisRunAndEveryLaterOne) {
  try {
    if (listVulkanDevices().empty()) GTEST_SKIP() << "no Vulkan device";
  } catch (const UserError& e) {
    GTEST_SKIP() << e.what();
  }
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(std::exit(runLostDeviceChild()), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace brdfgen::backends
