// The kernel ABI, written once: every kernel text around an include (check, fragment, and the
// push block of the scene and timing kernels) is built here from one preamble per language and
// stage, the push block from backends/kernel_abi.h's list, the record from vectors::BrdfInput.
// A new language adds its preamble here, not a copy of each kernel.
#pragma once
#include <string>

#include "model/syntax.h"

namespace brdfgen::conformance {

// Vulkan (SPIR-V from glslang, or from naga for WGSL), the GL driver, Dawn (WGSL through
// Tint), the host.
enum class Api { vulkan, opengl, dawn, cpu };

constexpr uint32_t kLocalSize = 64;

// The name the kernel includes the include by ("brdf_direct.glsl"); `stem` "brdf_shade" for
// the scene kernel.
std::string includeName(Language lang, const std::string& stem = "brdf_direct");

// The push block's declaration named brdf_push, with the fields of backends::kPushFields:
// Vulkan's push constants (a WGSL `var<immediate>` for naga), GL's uniforms at locations 0, 1,
// 2 (brdf_push_count ...), Dawn's uniform buffer at group 0 binding 2. `push` reads a field
// ("count" -> "brdf_push.count").
std::string pushBlock(Language lang, Api api);
std::string push(Api api, const std::string& field);

// What a GLSL compute kernel states before its #include: the version, glslang's include
// extension (Vulkan), and the precision statements GLSL ES requires. "" for HLSL and WGSL.
std::string versionLines(Language lang, Api api);

// A compute kernel's resources, in the order every compute kernel declares them: its local
// size (GLSL), the records in (binding 0, brdf_in), the results out (binding 1, brdf_out) and
// the push block. HLSL declares its [numthreads] on main, WGSL its @workgroup_size.
std::string computeResources(Language lang, Api api, uint32_t localSize = kLocalSize);

// A compute shader evaluating brdf_direct once per input record (vectors::BrdfInput).
std::string checkKernelSource(Language lang, Precision prec, Api api, const std::string& includeName);

// The fragment check kernel's push block, with the fields of backends::kFragmentPushFields:
// Vulkan's push constants (brdf_push.count), GL ES's uniforms (brdf_push_count), found by name.
std::string fragmentPushBlock(Language lang);

// The same evaluation in a fragment shader (Vulkan): vector i is the pixel
// (i % width, i / width), read from set 0 binding 0 and written as vec4(result, 1) to
// location 0 (fragmentPushBlock; see backends/vulkan_graphics.h).
// GLSL ES: a "#version 300 es" fragment shader for the GL ES context, the records read from an
// R32F texture (backends/opengl/fragment_program.h).
std::string fragmentCheckSource(Language lang, Precision prec, const std::string& includeName);

// "vec3 brdf_direct(vec3 n, ..., vec3 f0)" spelled for the target.
std::string entryPointSignature(Language lang, Precision prec);

}  // namespace brdfgen::conformance
