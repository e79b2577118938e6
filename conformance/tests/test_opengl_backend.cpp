// The OpenGL backend on whatever GL 4.5 device EGL gives (Mesa llvmpipe on a GPU-less
// box). Every test skips, saying why, when no context can be made.
#include <gtest/gtest.h>

#ifdef BRDFGEN_HAVE_OPENGL

#include <vulkan/vulkan.h>

#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "conformance/backends/opengl/backend.h"
#include "model/error.h"

namespace brdfgen::backends {
namespace {

// out[i] = in[i] * 2 + seed: exact in fp32 for the inputs below, so any device must
// match bit for bit.
constexpr const char* kDoubleKernel = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Inputs { float data[]; } inputs;
layout(std430, binding = 1) writeonly buffer Outputs { float data[]; } outputs;
layout(location = 0) uniform uint count;
layout(location = 1) uniform uint seed;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  outputs.data[i] = inputs.data[i] * 2.0 + float(seed);
}
)";

// A compute-bound kernel that reads no input, as time() expects.
constexpr const char* kSpinKernel = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 1) writeonly buffer Outputs { float data[]; } outputs;
layout(location = 0) uniform uint count;
layout(location = 1) uniform uint seed;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  uint h = i ^ seed;
  for (int k = 0; k < 1024; ++k) h = h * 747796405u + 2891336453u;
  outputs.data[i] = float(h & 0xffffu);
}
)";

KernelSource kernel(const char* glsl, std::string label) {
  KernelSource k;
  k.glsl = glsl;
  k.localSizeX = 64;
  k.label = std::move(label);
  return k;
}

std::vector<float> ramp(size_t n) {
  std::vector<float> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<float>(i % 4096) * 0.25f - 100.0f;
  return v;
}

// Runs the doubling kernel and checks every element, plus that the extra output
// elements the kernel does not write come back as NaN rather than stale data.
void expectDoubled(Program& program, uint32_t count, uint32_t seed) {
  const std::vector<float> in = ramp(count);
  std::vector<float> out(count + 3, 1.0f);
  const double ns = program.run(in, out, count, seed);
  EXPECT_TRUE(ns >= 0 || ns == -1.0) << ns;  // a tiny dispatch may be under the timer's tick
  size_t wrong = 0;
  for (uint32_t i = 0; i < count; ++i)
    if (out[i] != in[i] * 2.0f + static_cast<float>(seed) && wrong++ < 5)
      ADD_FAILURE() << "count " << count << ": out[" << i << "] = " << out[i];
  EXPECT_EQ(wrong, 0u) << "count " << count;
  for (uint32_t i = count; i < count + 3; ++i) EXPECT_TRUE(std::isnan(out[i])) << i;
}

std::string why() {
  try {
    openOpenGL("");
  } catch (const UserError& e) {
    return e.what();
  }
  return "openOpenGL succeeded";
}

class OpenGLBackend : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      backend_ = openOpenGL("");
    } catch (const UserError& e) {
      GTEST_SKIP() << e.what();
    }
  }
  std::unique_ptr<Backend> backend_;
};

TEST(OpenGLDevices, ListsLlvmpipe) {
  const std::vector<DeviceInfo> devices = listOpenGLDevices();
  if (devices.empty()) GTEST_SKIP() << why();
  bool llvmpipe = false;
  for (size_t i = 0; i < devices.size(); ++i) {
    const DeviceInfo& d = devices[i];
    EXPECT_EQ(d.backend, "opengl");
    EXPECT_EQ(d.index, i);
    EXPECT_FALSE(d.name.empty());
    EXPECT_FALSE(d.driver.empty());
    EXPECT_EQ(d.apiVersion, d.driverInfo);
    EXPECT_FALSE(d.shaderFloat16);
    if (d.name.starts_with("llvmpipe")) {
      llvmpipe = true;
      EXPECT_EQ(d.type, "cpu");
      EXPECT_NE(d.apiVersion.find("(Core Profile)"), std::string::npos) << d.apiVersion;
    }
  }
  if (!llvmpipe) GTEST_SKIP() << "no llvmpipe among the GL devices (first: " << devices[0].name << ")";
}

TEST_F(OpenGLBackend, SelectsByIndexAndName) {
  const std::string name = backend_->device().name;
  EXPECT_EQ(openOpenGL("0")->device().name, name);
  EXPECT_EQ(openOpenGL(name.substr(0, 4))->device().name.substr(0, 4), name.substr(0, 4));
  try {
    openOpenGL("no-such-gpu");
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-gpu"), std::string::npos) << e.what();
  }
}

TEST_F(OpenGLBackend, DoublesExactlyAndGrowsBuffers) {
  auto program = backend_->load(kernel(kDoubleKernel, "double"));
  expectDoubled(*program, 1000, 7);
  expectDoubled(*program, 100003, 3);  // buffers grow
  expectDoubled(*program, 1000, 0);    // and are reused, never stale
}

TEST_F(OpenGLBackend, CompileErrorIsOneLineWithLabel) {
  try {
    backend_->load(kernel("#version 450\nlayout(local_size_x = 64) in;\nvoid main() { x = ; }\n", "broken_kernel"));
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken_kernel"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST_F(OpenGLBackend, RefusesFloat16) {
  KernelSource k = kernel(kDoubleKernel, "half_kernel");
  k.usesFloat16 = true;
  try {
    backend_->load(k);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("fp32 only"), std::string::npos) << e.what();
  }
}

TEST_F(OpenGLBackend, RefusesLocalSizeMismatch) {
  KernelSource k = kernel(kDoubleKernel, "mismatch");
  k.localSizeX = 32;
  EXPECT_THROW(backend_->load(k), UserError);
}

TEST_F(OpenGLBackend, RefusesNonUintAbiUniform) {
  EXPECT_THROW(backend_->load(kernel(R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 1) writeonly buffer Outputs { float data[]; } outputs;
layout(location = 0) uniform float count;
void main() { outputs.data[gl_GlobalInvocationID.x] = count; }
)",
                                     "float_count")),
               UserError);
}

TEST_F(OpenGLBackend, TimesEachRepeat) {
  auto program = backend_->load(kernel(kSpinKernel, "spin"));
  const std::vector<double> ns = program->time(1 << 18, 1 << 18, 3, 42);
  ASSERT_EQ(ns.size(), 3u);
  // 2^28 multiply-adds take microseconds on any GPU; a bogus timer reads ~1 ns.
  for (double t : ns) EXPECT_GT(t, 1000.0);
  EXPECT_TRUE(program->time(64, 64, 0, 0).empty());
}

// The same kernels as GLSL ES 3.10 run on the ES 3.2 context beside the GL 4.5 one, whose buffers
// have no direct state access (bound to edit, mapped to read) and whose timer is
// GL_EXT_disjoint_timer_query.
std::string asEs(const char* glsl) {
  std::string es = glsl;
  es.replace(0, std::string("#version 450").size(), "#version 310 es\nprecision highp float;\nprecision highp int;");
  return es;
}

TEST_F(OpenGLBackend, EsKernelsDoubleExactlyOnTheEsContext) {
  if (backend_->device().esContext.empty()) GTEST_SKIP() << backend_->device().name << " has no OpenGL ES context";
  KernelSource k = kernel(kDoubleKernel, "double_es");
  k.glsl = asEs(kDoubleKernel);
  auto program = backend_->load(k);
  ASSERT_NE(program->device(), nullptr);
  EXPECT_TRUE(program->device()->apiVersion.starts_with("OpenGL ES 3.2")) << program->device()->apiVersion;
  expectDoubled(*program, 1000, 7);
  expectDoubled(*program, 100003, 3);
  expectDoubled(*program, 1000, 0);
}

TEST_F(OpenGLBackend, EsKernelsAreTimedWithTheDisjointTimerQuery) {
  if (backend_->device().esContext.empty()) GTEST_SKIP() << backend_->device().name << " has no OpenGL ES context";
  KernelSource k = kernel(kSpinKernel, "spin_es");
  k.glsl = asEs(kSpinKernel);
  auto program = backend_->load(k);
  const std::vector<double> ns = program->time(1 << 18, 1 << 18, 3, 42);
  ASSERT_EQ(ns.size(), 3u);
  if (ns[0] == -1.0) GTEST_SKIP() << "the ES context has no GL_EXT_disjoint_timer_query: device time n/a";
  for (double t : ns) EXPECT_GT(t, 1000.0);
}

TEST_F(OpenGLBackend, TwoBackendsAndProgramsOutlivingThem) {
  auto second = openOpenGL("");
  auto first = backend_->load(kernel(kDoubleKernel, "first"));
  auto other = second->load(kernel(kDoubleKernel, "second"));
  expectDoubled(*first, 500, 1);
  expectDoubled(*other, 700, 2);
  second.reset();  // shares the EGL display: must not terminate it under the first
  expectDoubled(*first, 900, 3);
  expectDoubled(*other, 300, 4);  // the program keeps its context alive
  backend_.reset();
  expectDoubled(*first, 100, 5);
}

// Each call makes the context current and lets go of it, so a backend may move between
// threads (one at a time).
TEST_F(OpenGLBackend, MovesBetweenThreads) {
  auto program = backend_->load(kernel(kDoubleKernel, "threads"));
  expectDoubled(*program, 256, 1);
  std::thread([&] { expectDoubled(*program, 512, 2); }).join();
  expectDoubled(*program, 128, 3);
}

// Both Mesa CPU drivers (lavapipe, llvmpipe) carry their own LLVM JIT; one process
// must be able to hold both, as the suite does when it compares the two paths.
TEST_F(OpenGLBackend, CoexistsWithVulkan) {
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pApplicationInfo = &app;
  VkInstance instance = VK_NULL_HANDLE;
  if (vkCreateInstance(&info, nullptr, &instance) != VK_SUCCESS) GTEST_SKIP() << "no Vulkan instance";
  uint32_t n = 1;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  vkEnumeratePhysicalDevices(instance, &n, &physical);
  if (n > 0 && physical) {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{};
    queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{};
    deviceInfo.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queue;
    vkCreateDevice(physical, &deviceInfo, nullptr, &device);
  }
  auto second = openOpenGL("");
  expectDoubled(*second->load(kernel(kDoubleKernel, "with_vulkan")), 4096, 9);
  backend_.reset();
  second.reset();  // the display goes down (and the GL driver unloads) with Vulkan alive
  expectDoubled(*openOpenGL("")->load(kernel(kDoubleKernel, "reopened")), 4096, 10);
  if (device) vkDestroyDevice(device, nullptr);
  vkDestroyInstance(instance, nullptr);
}

}  // namespace
}  // namespace brdfgen::backends

#else

TEST(OpenGLBackend, Unavailable) { GTEST_SKIP() << "built without EGL/OpenGL"; }

#endif
