// Facts about a compute kernel read off its SPIR-V, which the Vulkan backend checks at load
// time against what the kernel's KernelSource claims: a local size that disagrees, or a split
// dispatch of a kernel that ignores `base`, would otherwise give wrong numbers silently.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace brdfgen {

struct ComputeKernelFacts {
  // The x local size, from (in rising precedence) the LocalSize execution mode, LocalSizeId,
  // or a constant decorated BuiltIn WorkgroupSize (glslang always emits one); specialisation
  // constants count with their defaults, since the backend never specialises. Unset when it
  // cannot be read off the module.
  std::optional<uint32_t> localSizeX;
  // A push-constant block with at least three members: the kernel reads `base` (the third,
  // conformance/backends/backend.h's ABI), so a dispatch may be split.
  bool pushBase = false;
};

// Throws UserError "kernel 'LABEL' is not a valid SPIR-V module; regenerate it" when SPIRV-Tools'
// parser rejects the words.
ComputeKernelFacts computeKernelFacts(const std::vector<uint32_t>& words, const std::string& label);

}  // namespace brdfgen
