// The device side of the suite: a Backend owns one device (a Vulkan physical device,
// a GL context, or the CPU), loads compute programs onto it, and runs them over
// flat float buffers. Everything above this header is backend-agnostic.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace brdfgen::backends {

// Kernel ABI, shared by every backend and by the compute wrappers the generator emits:
//   set 0, binding 0: readonly std430 buffer { float data[]; }  inputs
//   set 0, binding 1: writeonly std430 buffer { float data[]; } outputs
//   push constants (Vulkan) / uniforms at locations 0, 1, 2 (GL) / a uniform buffer at binding 2
//   (Dawn), the fields of kernel_abi.h's list:
//       uint count;  // invocations that do work; the rest of the last workgroup returns
//       uint seed;   // free for the kernel (timing kernels hash it with the invocation)
//       uint base;   // Vulkan, optional: the kernel's index is gl_GlobalInvocationID.x + base.
//                    // Nonzero only when count needs more than maxComputeWorkGroupCount[0]
//                    // groups and the backend splits the dispatch; a kernel whose push
//                    // block stops at seed is refused (UserError) for such counts.
//   local size (localSizeX, 1, 1); the backend dispatches ceil(count / localSizeX) groups.

// The device watchdog: every wait for a device (a Vulkan fence, a GL sync) gives up after
// this many seconds (default 60, `--timeout S`) and throws DeviceFailure. A device that
// timed out or was lost is abandoned: later runs on it throw at once, and its objects are
// leaked rather than destroyed while it may still use them.
void setDeviceTimeout(double seconds);
double deviceTimeout();
constexpr double kDefaultDeviceTimeout = 60;

// A run that failed on the device (timeout, VK_ERROR_DEVICE_LOST): a failed check (exit
// 1), not bad input. The message is "device did not finish in S s ..." or "device lost ...".
class DeviceFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DeviceInfo {
  std::string backend;         // "vulkan", "opengl", "dawn", "cpu"
  uint32_t index = 0;          // position in that backend's device list
  std::string name;            // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string type;            // "cpu", "integrated-gpu", "discrete-gpu", "virtual-gpu", "other"
  std::string driver;          // e.g. "llvmpipe"
  std::string driverInfo;      // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
  std::string apiVersion;      // e.g. "1.3.230" or "4.5 (Core Profile) Mesa 22.3.6"
  bool shaderFloat16 = false;  // can run the fp16 variants
  // opengl: the version of the OpenGL ES context beside the desktop one, where GLSL ES kernels
  // run ("OpenGL ES 3.2 Mesa 22.3.6"); empty where the device gives none.
  std::string esContext;
};

constexpr unsigned kPastedLineBase = 10000000;  // above any include's line count (1 MiB cap)
constexpr size_t kMaxPastedFiles = 200;         // 200 * kPastedLineBase < 2^31

struct KernelSource {
  std::vector<uint32_t> spirv;    // Vulkan: a validated compute module, entry point "main"
  std::string glsl;               // OpenGL: a complete compute shader, "#version 450" (run on the GL 4.5 context)
                                  // or "#version 310 es" (on the ES 3.2 context)
  std::string wgsl;               // Dawn: a complete WGSL module (the include's text, then the kernel)
  uint32_t wgslIncludeLines = 0;  // WGSL: module lines 1..N are the include's (sourceNames[1])
  uint32_t localSizeX = 64;
  bool usesFloat16 = false;  // needs shaderFloat16 (Vulkan) — the GL backend refuses
  // OpenGL: `glsl` is GLSL ES's fragment check kernel, not a compute shader
  // (conformance/backends/opengl/fragment_program.h).
  bool fragment = false;
  std::string label;  // for error messages and the pipeline cache
  // OpenGL: the files pasted into `glsl` (0: the kernel itself). File k's line L is
  // numbered k * kPastedLineBase + L by a #line directive (Mesa reports the line of a
  // #line but not its source-string number), so the driver's "0:LINE(COL): error" names
  // the user's include and its line.
  std::vector<std::string> sourceNames;
  // CPU backend: the computation itself, on the host (inputs, outputs, count).
  std::function<void(std::span<const float>, std::span<float>, uint32_t)> host;
};

class Program {
 public:
  virtual ~Program() = default;
  // Runs `count` invocations over `input` and fills `output` (sizes are the kernel's
  // business; both must stay alive for the call). Reuses device buffers between calls,
  // growing them when needed. Returns the device time of the dispatch in nanoseconds
  // (timestamp queries), or a negative value when the device cannot time.
  virtual double run(std::span<const float> input, std::span<float> output, uint32_t count, uint32_t seed = 0) = 0;
  // Dispatches `count` invocations `repeats` times with no host transfer between them
  // (output buffer of `outputFloats` floats, input buffer left empty) and returns one
  // device time in nanoseconds per dispatch. For compute-bound timing kernels.
  virtual std::vector<double> time(uint32_t count, uint32_t outputFloats, int repeats, uint32_t seed = 0) = 0;
  // The device the program runs on, where it is not the backend's own: an OpenGL backend runs
  // GLSL ES on its ES context, which names itself. Null: the backend's device().
  virtual const DeviceInfo* device() const { return nullptr; }

  // The zero-copy form of run(): write the inputs into the span mapInput returns (valid
  // until the next call on this program), then runMapped, which returns the outputs where
  // the device wrote them (valid until the next call) and its device time in `deviceNs`.
  // Backends whose buffers the host maps (Vulkan) override both, so the harness copies
  // nothing; the default goes through run() with host vectors.
  virtual std::span<float> mapInput(size_t floats) {
    hostIn_.resize(floats);
    return hostIn_;
  }
  virtual std::span<const float> runMapped(uint32_t count, size_t outputFloats, double& deviceNs, uint32_t seed = 0) {
    hostOut_.resize(outputFloats);
    deviceNs = run(hostIn_, hostOut_, count, seed);
    return hostOut_;
  }

  // Double buffering for a pipelined caller (conformance/check/check.cpp): slots() pairs of input
  // and output memory, each used like mapInput/runMapped above, so that one thread can write
  // chunk k+1's inputs into one slot and another judge chunk k-1's outputs in a second while
  // chunk k runs in a third. A slot's spans stay valid until that slot is mapped or run
  // again. mapInputSlot and runMappedSlot are called from one thread; the spans' memory may
  // be read and written from any thread between those calls. The default is one slot: the
  // mapInput/runMapped pair (mapInput(0) keeps the buffer mapInput last returned).
  virtual unsigned slots() const { return 1; }
  virtual std::span<float> mapInputSlot(unsigned /*slot*/, size_t floats) { return mapInput(floats); }
  virtual std::span<const float> runMappedSlot(unsigned /*slot*/, uint32_t count, size_t outputFloats,
                                               double& deviceNs) {
    return runMapped(count, outputFloats, deviceNs);
  }

 private:
  std::vector<float> hostIn_, hostOut_;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual const DeviceInfo& device() const = 0;
  // Throws brdfgen::UserError when the device cannot run it (e.g. fp16 unsupported).
  virtual std::unique_ptr<Program> load(const KernelSource& kernel) = 0;
};

}  // namespace brdfgen::backends
