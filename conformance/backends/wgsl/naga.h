// naga (wgpu's shader translator, npm naga-wasm in the run's Node worker): WGSL parsed,
// validated and written as SPIR-V for the Vulkan device.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace brdfgen::backends::wgsl {

struct NagaResult {
  bool ok = false;
  std::vector<uint32_t> words;
  int line = 0, column = 0;  // of the first error, in the module; 0 when naga gave none
  std::string message;       // naga's one-line summary and its label ("expected expression, found ';'")
};

// Throws WorkerUnavailable (node_worker.h) when Node or naga-wasm is missing.
NagaResult nagaSpirv(const std::string& wgsl);
std::string nagaVersion();  // "30.0.1"; "" when unavailable

}  // namespace brdfgen::backends::wgsl
