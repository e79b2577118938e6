// The include front end: include text in, wrapped in the check kernel and compiled with
// glslang + validated with SPIRV-Tools (conformance/kernel.h) -> a kernel or one UserError
// (the compile error), never a crash. HLSL when the text mentions float3, fp16 when it
// mentions float16_t or half (so the golden includes are seeds of their own language).
#include <cstddef>
#include <cstdint>
#include <string>

#include "conformance/kernel.h"
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using namespace brdfgen;
  const Language lang = text.find("float3") != std::string::npos ? Language::hlsl : Language::glsl;
  const Precision prec = text.find("float16_t") != std::string::npos || text.find("half") != std::string::npos
                             ? Precision::fp16
                             : Precision::fp32;
  try {
    const auto kernel = conformance::buildCheckKernel(text, lang, prec, conformance::Api::vulkan, "fuzz");
    if (kernel.spirv.empty()) __builtin_trap();
  } catch (const UserError&) {
  }
  return 0;
}
