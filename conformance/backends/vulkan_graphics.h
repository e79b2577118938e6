// The Vulkan graphics path: a vertex + fragment pipeline drawing one full-screen triangle
// into offscreen R32G32B32A32_SFLOAT colour targets (no window, no swapchain), on the
// device a Vulkan Backend opened (conformance/backends/vulkan_backend.h). The fragment
// shader reads set 0 binding 0 (a readonly storage buffer of floats) and push constants
// (fragment stage, at most 128 bytes); each colour target is read back as RGBA floats,
// row-major, top row first (Vulkan's framebuffer origin: gl_FragCoord (0.5, 0.5) is the
// first pixel).
//
// Uses for it: `check --stage fragment` (one test vector per pixel, fragmentCheckProgram
// below) and `brdfgen render` (analytic spheres, conformance/render/).
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/backends/kernel_abi.h"

namespace brdfgen::backends {

struct GraphicsSource {
  std::vector<uint32_t> vertexSpirv;    // entry point "main"
  std::vector<uint32_t> fragmentSpirv;  // entry point "main", writes locations 0..colourTargets-1
  uint32_t colourTargets = 1;
  uint32_t pushBytes = 16;   // size of the fragment stage's push block (multiple of 4, <= 128)
  bool usesFloat16 = false;  // needs shaderFloat16
  std::string label;
};

class GraphicsProgram {
 public:
  virtual ~GraphicsProgram() = default;
  // Room for `floats` input floats in the device's own (mapped) storage buffer, valid until
  // the next call on this program.
  virtual std::span<float> mapInput(size_t floats) = 0;
  // Draws width x height pixels with the mapped input bound and `push` as push constants;
  // returns each colour target's pixels (4 floats each), valid until the next call.
  virtual std::vector<std::span<const float>> draw(uint32_t width, uint32_t height,
                                                   std::span<const std::byte> push) = 0;
  virtual const DeviceInfo& device() const = 0;
};

// Throws brdfgen::UserError (one line, with the fix) when `backend` is not a Vulkan backend,
// its queue has no graphics bit, the device cannot render to R32G32B32A32_SFLOAT, lacks
// shaderFloat16 for an fp16 shader, or rejects the shaders.
std::unique_ptr<GraphicsProgram> loadGraphics(Backend& backend, const GraphicsSource& source);

// The largest width x height loadGraphics' targets may have on this backend's device.
uint32_t maxGraphicsExtent(Backend& backend);

// The check kernel's Program over a fragment shader: invocation i is the pixel
// (i % width, i / width) of a kFragmentCheckWidth-wide target; the shader's push block is
// kernel_abi.h's FragmentPushConstants and it writes vec4(brdf_direct(...), 1) to location 0.
// run() returns the first three channels of each pixel; it cannot time (returns -1, and
// time() throws UserError).
std::unique_ptr<Program> fragmentCheckProgram(Backend& backend, const GraphicsSource& source);

}  // namespace brdfgen::backends
