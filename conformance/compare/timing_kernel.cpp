#include "conformance/compare/timing_kernel.h"

#include <fmt/format.h>

#include "conformance/kernel/abi.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "model/error.h"

namespace brdfgen::compare {

std::string timingKernelSource(Language lang, Precision prec, const std::string& includeName) {
  const Syntax s(lang, prec);
  const std::string r3 = s.identifier("real3"), r = s.identifier("real");
  // v and l are n * 1.1 plus an offset of length < 0.87: always above the surface, as a
  // renderer shades them. f0 follows the metalness workflow.
  if (lang == Language::glsl)
    return fmt::format(
        R"({version}#include "{inc}"

{resources}
// PCG hash [Jarzynski and Olano 2020, "Hash Functions for GPU Rendering"]
uint brdf_pcg(uint v)
{{
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}}

// Four values in [0, 1] from the four bytes of a word.
vec4 brdf_unorm4(uint h) {{ return vec4(uvec4(h, h >> 8u, h >> 16u, h >> 24u) & 255u) * (1.0 / 255.0); }}

void main()
{{
    uint i = gl_GlobalInvocationID.x + brdf_push.base;
    if (i >= brdf_push.count) return;
    uint h = brdf_pcg(i ^ brdf_pcg(brdf_push.seed));
    vec3 n = normalize(brdf_unorm4(h).xyz * 2.0 - 1.0);
    h = brdf_pcg(h);
    vec3 albedo = brdf_unorm4(h).xyz;
    vec3 acc = vec3(0.0);
    for (uint k = 0u; k < {evals}u; ++k)
    {{
        h = h * 1664525u + 1013904223u;
        vec4 a = brdf_unorm4(h);
        vec4 b = brdf_unorm4(h * 747796405u + 2891336453u);
        vec3 v = normalize(n * 1.1 + (a.xyz - 0.5));
        vec3 l = normalize(n * 1.1 + (b.xyz - 0.5));
        vec3 f0 = mix(vec3(0.04), albedo, b.w);
        acc += vec3(brdf_direct({r3}(n), {r3}(v), {r3}(l), {r3}(albedo), {r}(a.w), {r}(b.w), {r3}(f0)));
    }}
    brdf_out[i] = acc.x + acc.y + acc.z;
}}
)",
        fmt::arg("inc", includeName), fmt::arg("ls", kTimingLocalSize), fmt::arg("evals", kEvaluationsPerInvocation),
        fmt::arg("r3", r3), fmt::arg("r", r),
        fmt::arg("version", conformance::versionLines(lang, conformance::Api::vulkan)),
        fmt::arg("resources", conformance::computeResources(lang, conformance::Api::vulkan, kTimingLocalSize)));
  return fmt::format(
      R"(#include "{inc}"

{resources}
// PCG hash [Jarzynski and Olano 2020, "Hash Functions for GPU Rendering"]
uint brdf_pcg(uint v)
{{
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}}

// Four values in [0, 1] from the four bytes of a word.
float4 brdf_unorm4(uint h) {{ return float4(uint4(h, h >> 8u, h >> 16u, h >> 24u) & 255u) * (1.0 / 255.0); }}

[numthreads({ls}, 1, 1)]
void main(uint3 id : SV_DispatchThreadID)
{{
    uint i = id.x + brdf_push.base;
    if (i >= brdf_push.count) return;
    uint h = brdf_pcg(i ^ brdf_pcg(brdf_push.seed));
    float3 n = normalize(brdf_unorm4(h).xyz * 2.0 - 1.0);
    h = brdf_pcg(h);
    float3 albedo = brdf_unorm4(h).xyz;
    float3 acc = float3(0.0, 0.0, 0.0);
    for (uint k = 0u; k < {evals}u; ++k)
    {{
        h = h * 1664525u + 1013904223u;
        float4 a = brdf_unorm4(h);
        float4 b = brdf_unorm4(h * 747796405u + 2891336453u);
        float3 v = normalize(n * 1.1 + (a.xyz - 0.5));
        float3 l = normalize(n * 1.1 + (b.xyz - 0.5));
        float3 f0 = lerp(float3(0.04, 0.04, 0.04), albedo, b.w);
        acc += (float3)brdf_direct(({r3})n, ({r3})v, ({r3})l, ({r3})albedo, ({r})a.w, ({r})b.w, ({r3})f0);
    }}
    brdf_out[i] = acc.x + acc.y + acc.z;
}}
)",
      fmt::arg("inc", includeName), fmt::arg("ls", kTimingLocalSize), fmt::arg("evals", kEvaluationsPerInvocation),
      fmt::arg("r3", r3), fmt::arg("r", r),
      fmt::arg("resources", conformance::computeResources(lang, conformance::Api::vulkan, kTimingLocalSize)));
}

backends::KernelSource buildTimingKernel(const std::string& includeText, Language lang, Precision prec,
                                         const std::string& label) {
  if (lang == Language::wgsl || lang == Language::glsl_es)
    throw UserError("compare times " + std::string(name(lang)) + " on no backend yet: use --lang glsl or hlsl");
  const std::string includeName = conformance::includeName(lang);
  CompileRequest req;
  req.lang = lang;
  req.source = timingKernelSource(lang, prec, includeName);
  req.label = label;
  req.includes[includeName] = includeText;
  req.hlsl16BitTypes = prec == Precision::fp16;  // fp32 HLSL as DXC compiles it by default
  backends::KernelSource k;
  k.spirv = optimize(compile(req).words, label);
  k.localSizeX = kTimingLocalSize;
  k.usesFloat16 = prec == Precision::fp16;
  k.label = label;
  return k;
}

std::string nullInclude(Language lang, Precision prec) {
  const Syntax s(lang, prec);
  // No builtins: nothing for the Syntax to supply helpers for.
  return s.prelude() + spell(R"(// brdfgen compare: the null BRDF (kernel overhead only)
real3 brdf_direct(real3 n, real3 v, real3 l, real3 albedo, real roughness, real metalness, real3 f0)
{
    return albedo * l.z + f0 * (roughness + metalness) + v * n.x;
}
)",
                             s);
}

}  // namespace brdfgen::compare
