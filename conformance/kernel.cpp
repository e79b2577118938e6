#include "conformance/kernel.h"

#include <fmt/format.h>

#include "gen/compiler.h"
#include "gen/error.h"

namespace brdfgen::conformance {

std::string checkKernelSource(Language lang, Precision prec, Api api, const std::string& includeName) {
  const Syntax s(lang, prec);
  const std::string r3 = s.identifier("real3"), r = s.identifier("real");
  if (lang == Language::glsl) {
    const std::string head =
        api == Api::vulkan
            ? "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"" + includeName + "\"\n"
            : "#version 450\n#include \"" + includeName + "\"\n";  // pasted by buildCheckKernel
    const std::string params =
        api == Api::vulkan ? "layout(push_constant) uniform BrdfPush { uint count; uint seed; } brdf_push;\n"
                             "#define BRDF_COUNT brdf_push.count\n"
                           : "layout(location = 0) uniform uint brdf_count;\n"
                             "layout(location = 1) uniform uint brdf_seed;\n"
                             "#define BRDF_COUNT brdf_count\n";
    return head + fmt::format(R"(
layout(local_size_x = {ls}) in;
layout(std430, binding = 0) readonly buffer BrdfInputs {{ float brdf_in[]; }};
layout(std430, binding = 1) writeonly buffer BrdfOutputs {{ float brdf_out[]; }};
{params}
{r3} brdf_load3(uint at) {{ return {r3}(vec3(brdf_in[at], brdf_in[at + 1u], brdf_in[at + 2u])); }}

void main()
{{
    uint i = gl_GlobalInvocationID.x;
    if (i >= BRDF_COUNT) return;
    uint b = i * 17u;
    vec3 c = vec3(brdf_direct(brdf_load3(b), brdf_load3(b + 3u), brdf_load3(b + 6u), brdf_load3(b + 9u),
                              {r}(brdf_in[b + 12u]), {r}(brdf_in[b + 13u]), brdf_load3(b + 14u)));
    brdf_out[i * 3u] = c.x;
    brdf_out[i * 3u + 1u] = c.y;
    brdf_out[i * 3u + 2u] = c.z;
}}
)",
                              fmt::arg("ls", kLocalSize), fmt::arg("params", params), fmt::arg("r3", r3),
                              fmt::arg("r", r));
  }
  if (api == Api::opengl) throw UserError("the opengl backend runs GLSL only; use --lang glsl");
  return fmt::format(R"(#include "{inc}"

struct BrdfPush {{ uint count; uint seed; }};
[[vk::push_constant]] BrdfPush brdf_push;
[[vk::binding(0, 0)]] StructuredBuffer<float> brdf_in;
[[vk::binding(1, 0)]] RWStructuredBuffer<float> brdf_out;

{r3} brdf_load3(uint at) {{ return ({r3})float3(brdf_in[at], brdf_in[at + 1], brdf_in[at + 2]); }}

[numthreads({ls}, 1, 1)]
void main(uint3 id : SV_DispatchThreadID)
{{
    uint i = id.x;
    if (i >= brdf_push.count) return;
    uint b = i * 17;
    float3 c = (float3)brdf_direct(brdf_load3(b), brdf_load3(b + 3), brdf_load3(b + 6), brdf_load3(b + 9),
                                   ({r})brdf_in[b + 12], ({r})brdf_in[b + 13], brdf_load3(b + 14));
    brdf_out[i * 3] = c.x;
    brdf_out[i * 3 + 1] = c.y;
    brdf_out[i * 3 + 2] = c.z;
}}
)",
                     fmt::arg("inc", includeName), fmt::arg("ls", kLocalSize), fmt::arg("r3", r3),
                     fmt::arg("r", r));
}

Api apiOf(const std::string& backend) {
  if (backend == "opengl") return Api::opengl;
  if (backend == "cpu") return Api::cpu;
  return Api::vulkan;
}

backends::KernelSource buildCheckKernel(const std::string& includeText, Language lang, Precision prec,
                                        Api api, const std::string& label) {
  const std::string includeName = lang == Language::glsl ? "brdf_direct.glsl" : "brdf_direct.hlsl";
  backends::KernelSource k;
  k.localSizeX = kLocalSize;
  k.usesFloat16 = prec == Precision::fp16;
  k.label = label;
  std::string source = checkKernelSource(lang, prec, api, includeName);
  if (api == Api::opengl) {
    const std::string directive = "#include \"" + includeName + "\"\n";
    source.replace(source.find(directive), directive.size(), includeText);
    k.glsl = std::move(source);
    return k;
  }
  CompileRequest req;
  req.lang = lang;
  req.source = std::move(source);
  req.label = label;
  req.includes[includeName] = includeText;
  k.spirv = compile(req).words;
  return k;
}

std::string fragmentCheckSource(Language lang, Precision prec, const std::string& includeName) {
  const Syntax s(lang, prec);
  const std::string r3 = s.identifier("real3"), r = s.identifier("real");
  if (lang == Language::glsl)
    return fmt::format(R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "{inc}"

layout(std430, set = 0, binding = 0) readonly buffer BrdfInputs {{ float brdf_in[]; }};
layout(push_constant) uniform BrdfPush {{ uint count; uint width; }} brdf_push;
layout(location = 0) out vec4 brdf_colour;

{r3} brdf_load3(uint at) {{ return {r3}(vec3(brdf_in[at], brdf_in[at + 1u], brdf_in[at + 2u])); }}

void main()
{{
    uint i = uint(gl_FragCoord.y) * brdf_push.width + uint(gl_FragCoord.x);
    if (i >= brdf_push.count) {{ brdf_colour = vec4(0.0); return; }}
    uint b = i * 17u;
    vec3 c = vec3(brdf_direct(brdf_load3(b), brdf_load3(b + 3u), brdf_load3(b + 6u), brdf_load3(b + 9u),
                              {r}(brdf_in[b + 12u]), {r}(brdf_in[b + 13u]), brdf_load3(b + 14u)));
    brdf_colour = vec4(c, 1.0);
}}
)",
                       fmt::arg("inc", includeName), fmt::arg("r3", r3), fmt::arg("r", r));
  return fmt::format(R"(#include "{inc}"

struct BrdfPush {{ uint count; uint width; }};
[[vk::push_constant]] BrdfPush brdf_push;
[[vk::binding(0, 0)]] StructuredBuffer<float> brdf_in;

{r3} brdf_load3(uint at) {{ return ({r3})float3(brdf_in[at], brdf_in[at + 1], brdf_in[at + 2]); }}

float4 main(float4 brdf_position : SV_Position) : SV_Target0
{{
    uint i = uint(brdf_position.y) * brdf_push.width + uint(brdf_position.x);
    if (i >= brdf_push.count) return float4(0.0, 0.0, 0.0, 0.0);
    uint b = i * 17;
    float3 c = (float3)brdf_direct(brdf_load3(b), brdf_load3(b + 3), brdf_load3(b + 6), brdf_load3(b + 9),
                                   ({r})brdf_in[b + 12], ({r})brdf_in[b + 13], brdf_load3(b + 14));
    return float4(c, 1.0);
}}
)",
                     fmt::arg("inc", includeName), fmt::arg("r3", r3), fmt::arg("r", r));
}

const std::vector<uint32_t>& fullScreenVertexSpirv() {
  static const std::vector<uint32_t> words = [] {
    CompileRequest req;
    req.lang = Language::glsl;
    req.stage = Stage::vertex;
    req.label = "full-screen triangle";
    req.source = R"(#version 450
void main()
{
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";
    return compile(req).words;
  }();
  return words;
}

backends::GraphicsSource buildFragmentCheckKernel(const std::string& includeText, Language lang, Precision prec,
                                                  const std::string& label) {
  const std::string includeName = lang == Language::glsl ? "brdf_direct.glsl" : "brdf_direct.hlsl";
  CompileRequest req;
  req.lang = lang;
  req.stage = Stage::fragment;
  req.source = fragmentCheckSource(lang, prec, includeName);
  req.label = label + " [fragment]";
  req.includes[includeName] = includeText;
  backends::GraphicsSource g;
  g.vertexSpirv = fullScreenVertexSpirv();
  g.fragmentSpirv = compile(req).words;
  g.colourTargets = 1;
  g.pushBytes = 16;
  g.usesFloat16 = prec == Precision::fp16;
  g.label = req.label;
  return g;
}

const char* name(Stage stage) {
  switch (stage) {
    case Stage::compute:
      return "compute";
    case Stage::fragment:
      return "fragment";
    case Stage::vertex:
      return "vertex";
  }
  return "?";
}

}  // namespace brdfgen::conformance
