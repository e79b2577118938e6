#include "conformance/kernel/abi.h"

#include <fmt/format.h>

#include <cstddef>

#include "conformance/backends/kernel_abi.h"
#include "conformance/vectors/vectors.h"
#include "model/error.h"

namespace brdfgen::conformance {

namespace {

using vectors::BrdfInput;

// A field's offset in the record, in floats.
constexpr unsigned at(size_t bytes) { return static_cast<unsigned>(bytes / sizeof(float)); }

// The call of brdf_direct on record b's fields, in the record's order (vectors::BrdfInput).
std::string recordCall(Language lang, Precision prec) {
  const Syntax s(lang, prec);
  const std::string r = s.identifier("real");
  const char* u = lang == Language::hlsl ? "" : "u";
  auto vec = [&](size_t offset) { return fmt::format("brdf_load3(b + {}{})", at(offset), u); };
  auto scalar = [&](size_t offset) {
    return lang == Language::hlsl ? fmt::format("({})brdf_in[b + {}]", r, at(offset))
                                  : fmt::format("{}(brdf_in[b + {}{}])", r, at(offset), u);
  };
  return fmt::format("brdf_direct({}, {}, {}, {},\n        {}, {}, {})", vec(offsetof(BrdfInput, n)),
                     vec(offsetof(BrdfInput, v)), vec(offsetof(BrdfInput, l)), vec(offsetof(BrdfInput, albedo)),
                     scalar(offsetof(BrdfInput, roughness)), scalar(offsetof(BrdfInput, metalness)),
                     vec(offsetof(BrdfInput, f0)));
}

// brdf_load3: three floats of the record as the target's real3.
std::string load3(Language lang, Precision prec) {
  const std::string r3 = Syntax(lang, prec).identifier("real3");
  switch (lang) {
    case Language::glsl:
    case Language::glsl_es:
      return fmt::format(
          "{0} brdf_load3(uint at) {{ return {0}(vec3(brdf_in[at], brdf_in[at + 1u], brdf_in[at + 2u])); }}\n", r3);
    case Language::hlsl:
      return fmt::format(
          "{0} brdf_load3(uint at) {{ return ({0})float3(brdf_in[at], brdf_in[at + 1], brdf_in[at + 2]); }}\n", r3);
    case Language::wgsl:
      return fmt::format(
          "fn brdf_load3(at: u32) -> {0} {{ return {0}(vec3f(brdf_in[at], brdf_in[at + 1u], brdf_in[at + 2u])); }}\n",
          r3);
  }
  return "";
}

}  // namespace

std::string includeName(Language lang, const std::string& stem) { return stem + "." + std::string(name(lang)); }

std::string push(Api api, const std::string& field) {
  return api == Api::opengl ? "brdf_push_" + field : "brdf_push." + field;
}

std::string pushBlock(Language lang, Api api) {
  std::string fields;
  if (isGlsl(lang) && api == Api::opengl) {
    std::string out;
    for (size_t i = 0; i < backends::kPushFields.size(); ++i)
      out += fmt::format("layout(location = {}) uniform uint brdf_push_{};\n", i, backends::kPushFields[i]);
    return out;
  }
  for (std::string_view f : backends::kPushFields)
    fields +=
        lang == Language::wgsl ? fmt::format("{}{}: u32", fields.empty() ? "" : ", ", f) : fmt::format(" uint {};", f);
  switch (lang) {
    case Language::glsl:
    case Language::glsl_es: return "layout(push_constant) uniform BrdfPush {" + fields + " } brdf_push;\n";
    case Language::hlsl:
      return "struct BrdfPush {" + fields + " };\n[[vk::push_constant]] ConstantBuffer<BrdfPush> brdf_push;\n";
    case Language::wgsl:
      return "struct BrdfPush { " + fields + " }\n" +
             (api == Api::dawn ? "@group(0) @binding(2) var<uniform> brdf_push: BrdfPush;\n"
                               : "var<immediate> brdf_push: BrdfPush;\n");
  }
  return "";
}

std::string versionLines(Language lang, Api api) {
  if (!isGlsl(lang)) return "";
  // GLSL ES 3.10: compute shaders and SSBOs; highp stated before the include, which relies on
  // the shader around it for its precision (#extension lines come before any statement).
  const bool es = lang == Language::glsl_es;
  const std::string version = es ? "#version 310 es\n" : "#version 450\n";
  const std::string precision = es ? "precision highp float;\nprecision highp int;\n" : "";
  // The GL driver has no #include: the include is pasted there (kernel/gl_paste.h).
  return version + (api == Api::vulkan ? "#extension GL_GOOGLE_include_directive : require\n" : "") + precision;
}

std::string computeResources(Language lang, Api api, uint32_t localSize) {
  switch (lang) {
    case Language::glsl:
    case Language::glsl_es:
      return fmt::format(
                 "layout(local_size_x = {}) in;\n"
                 "layout(std430, binding = 0) readonly buffer BrdfInputs {{ float brdf_in[]; }};\n"
                 "layout(std430, binding = 1) writeonly buffer BrdfOutputs {{ float brdf_out[]; }};\n",
                 localSize) +
             pushBlock(lang, api);
    case Language::hlsl:
      return pushBlock(lang, api) +
             "[[vk::binding(0, 0)]] StructuredBuffer<float> brdf_in;\n"
             "[[vk::binding(1, 0)]] RWStructuredBuffer<float> brdf_out;\n";
    case Language::wgsl:
      return "@group(0) @binding(0) var<storage, read> brdf_in: array<f32>;\n"
             "@group(0) @binding(1) var<storage, read_write> brdf_out: array<f32>;\n" +
             pushBlock(lang, api);
  }
  return "";
}

std::string fragmentPushBlock(Language lang) {
  std::string fields;
  for (std::string_view f : backends::kFragmentPushFields)
    fields += lang == Language::glsl_es ? fmt::format("uniform uint brdf_push_{};\n", f) : fmt::format(" uint {};", f);
  switch (lang) {
    case Language::glsl: return "layout(push_constant) uniform BrdfPush {" + fields + " } brdf_push;\n";
    case Language::glsl_es: return fields;  // 300 es uniforms have no locations: found by name
    case Language::hlsl: return "struct BrdfPush {" + fields + " };\n[[vk::push_constant]] BrdfPush brdf_push;\n";
    case Language::wgsl: break;
  }
  throw UserError("the fragment path takes GLSL, HLSL and GLSL ES; wgsl runs as a compute kernel");
}

std::string checkKernelSource(Language lang, Precision prec, Api api, const std::string& inc) {
  const unsigned record = vectors::kInputFloats, out = vectors::kOutputFloats;
  static_assert(vectors::kOutputFloats == 3, "the kernels store x, y, z");
  const std::string call = recordCall(lang, prec);
  if (api == Api::opengl && !isGlsl(lang))
    throw UserError("the opengl backend runs GLSL and GLSL ES only; use --lang glsl or glsl-es");
  if (api == Api::dawn && lang != Language::wgsl)
    throw UserError("the dawn backend runs WGSL only; use --lang wgsl (or --backend vulkan for GLSL and HLSL)");
  switch (lang) {
    case Language::glsl:
    case Language::glsl_es: {
      const std::string head = versionLines(lang, api) + "#include \"" + inc + "\"\n";
      return head + fmt::format(R"(
{resources}
{load3}
void main()
{{
    uint i = gl_GlobalInvocationID.x + {base};
    if (i >= {count}) return;
    uint b = i * {record}u;
    vec3 c = vec3({call});
    brdf_out[i * {out}u] = c.x;
    brdf_out[i * {out}u + 1u] = c.y;
    brdf_out[i * {out}u + 2u] = c.z;
}}
)",
                                fmt::arg("resources", computeResources(lang, api)),
                                fmt::arg("load3", load3(lang, prec)), fmt::arg("base", push(api, "base")),
                                fmt::arg("count", push(api, "count")), fmt::arg("record", record), fmt::arg("out", out),
                                fmt::arg("call", call));
    }
    case Language::hlsl:
      return fmt::format(R"(#include "{inc}"

{resources}
{load3}
[numthreads({ls}, 1, 1)]
void main(uint3 id : SV_DispatchThreadID)
{{
    uint i = id.x + brdf_push.base;
    if (i >= brdf_push.count) return;
    uint b = i * {record};
    float3 c = (float3){call};
    brdf_out[i * {out}] = c.x;
    brdf_out[i * {out} + 1] = c.y;
    brdf_out[i * {out} + 2] = c.z;
}}
)",
                         fmt::arg("inc", inc), fmt::arg("resources", computeResources(lang, api)),
                         fmt::arg("load3", load3(lang, prec)), fmt::arg("ls", kLocalSize), fmt::arg("record", record),
                         fmt::arg("out", out), fmt::arg("call", call));
    case Language::wgsl:
      // WGSL has no #include: the kernel is the include's text followed by this (kernel.cpp).
      return fmt::format(R"(
{resources}
{load3}
@compute @workgroup_size({ls})
fn main(@builtin(global_invocation_id) brdf_id: vec3u)
{{
    let i = brdf_id.x + brdf_push.base;
    if (i >= brdf_push.count) {{ return; }}
    let b = i * {record}u;
    let c = vec3f({call});
    brdf_out[i * {out}u] = c.x;
    brdf_out[i * {out}u + 1u] = c.y;
    brdf_out[i * {out}u + 2u] = c.z;
}}
)",
                         fmt::arg("resources", computeResources(lang, api)), fmt::arg("load3", load3(lang, prec)),
                         fmt::arg("ls", kLocalSize), fmt::arg("record", record), fmt::arg("out", out),
                         fmt::arg("call", call));
  }
  return "";
}

std::string fragmentCheckSource(Language lang, Precision prec, const std::string& inc) {
  const unsigned record = vectors::kInputFloats;
  const std::string call = recordCall(lang, prec);
  if (lang == Language::glsl)
    return fmt::format(R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "{inc}"

layout(std430, set = 0, binding = 0) readonly buffer BrdfInputs {{ float brdf_in[]; }};
{push}layout(location = 0) out vec4 brdf_colour;

{load3}
void main()
{{
    uint i = uint(gl_FragCoord.y) * brdf_push.width + uint(gl_FragCoord.x);
    if (i >= brdf_push.count) {{ brdf_colour = vec4(0.0); return; }}
    uint b = i * {record}u;
    vec3 c = vec3({call});
    brdf_colour = vec4(c, 1.0);
}}
)",
                       fmt::arg("inc", inc), fmt::arg("load3", load3(lang, prec)), fmt::arg("record", record),
                       fmt::arg("call", call), fmt::arg("push", fragmentPushBlock(lang)));
  if (lang == Language::glsl_es)
    // GLSL ES 3.00 has no storage buffers in the fragment stage: the records arrive as the texels of
    // an R32F texture, brdf_in_width wide (float k of the input is texel (k % width, k / width)),
    // fetched exactly (texelFetch filters nothing) into a private copy of the vector's record, so
    // brdf_load3 and the call read it as the compute kernel reads its buffer. 300 es uniforms have
    // no locations: the backend finds them by name. Pixel (x, y) counts y from the bottom (GL's
    // window origin), as glReadPixels returns the rows.
    return fmt::format(R"(#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
#include "{inc}"

uniform sampler2D brdf_in_texels;
uniform uint brdf_in_width;
{push}layout(location = 0) out vec4 brdf_colour;

float brdf_in[{record}];
{load3}
void main()
{{
    uint i = uint(gl_FragCoord.y) * brdf_push_width + uint(gl_FragCoord.x);
    if (i >= brdf_push_count) {{ brdf_colour = vec4(0.0); return; }}
    for (uint k = 0u; k < {record}u; ++k)
    {{
        uint at = i * {record}u + k;
        brdf_in[k] = texelFetch(brdf_in_texels, ivec2(int(at % brdf_in_width), int(at / brdf_in_width)), 0).r;
    }}
    uint b = 0u;
    vec3 c = vec3({call});
    brdf_colour = vec4(c, 1.0);
}}
)",
                       fmt::arg("inc", inc), fmt::arg("load3", load3(lang, prec)), fmt::arg("record", record),
                       fmt::arg("call", call), fmt::arg("push", fragmentPushBlock(lang)));
  if (lang == Language::wgsl)
    throw UserError("the fragment path takes GLSL, HLSL and GLSL ES; wgsl runs as a compute kernel");
  return fmt::format(R"(#include "{inc}"

{push}[[vk::binding(0, 0)]] StructuredBuffer<float> brdf_in;

{load3}
float4 main(float4 brdf_position : SV_Position) : SV_Target0
{{
    uint i = uint(brdf_position.y) * brdf_push.width + uint(brdf_position.x);
    if (i >= brdf_push.count) return float4(0.0, 0.0, 0.0, 0.0);
    uint b = i * {record};
    float3 c = (float3){call};
    return float4(c, 1.0);
}}
)",
                     fmt::arg("inc", inc), fmt::arg("load3", load3(lang, prec)), fmt::arg("record", record),
                     fmt::arg("call", call), fmt::arg("push", fragmentPushBlock(lang)));
}

std::string entryPointSignature(Language lang, Precision prec) {
  const Syntax s(lang, prec);
  const std::string r3 = s.identifier("real3"), r = s.identifier("real");
  if (lang == Language::wgsl)
    return fmt::format(
        "fn brdf_direct(n: {0}, v: {0}, l: {0}, albedo: {0}, roughness: {1}, metalness: {1}, f0: {0}) -> {0}", r3, r);
  return fmt::format("{0} brdf_direct({0} n, {0} v, {0} l, {0} albedo, {1} roughness, {1} metalness, {0} f0)", r3, r);
}

}  // namespace brdfgen::conformance
