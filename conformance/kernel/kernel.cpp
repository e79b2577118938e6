#include "conformance/kernel/kernel.h"

#include <fmt/format.h>

#include "conformance/backends/kernel_abi.h"
#include "conformance/kernel/compile_user.h"
#include "conformance/kernel/gl_paste.h"
#include "conformance/kernel/include_abi.h"
#include "conformance/kernel/include_scan.h"
#include "conformance/kernel/wgsl_kernel.h"
#include "gen/compiler.h"
#include "gen/include_file.h"
#include "model/error.h"

namespace brdfgen::conformance {

Api apiOf(const std::string& backend) {
  if (backend == "opengl") return Api::opengl;
  if (backend == "cpu") return Api::cpu;
  if (backend == "dawn") return Api::dawn;
  return Api::vulkan;
}

backends::KernelSource buildCheckKernel(const std::string& includeText, Language lang, Precision prec, Api api,
                                        const std::string& label, const IncludeOrigin* origin) {
  const std::string includeName = conformance::includeName(lang);
  const std::string shown = origin ? origin->path : includeName;
  if (lang == Language::wgsl) return buildWgslCheckKernel(includeText, prec, api, label, shown);
  backends::KernelSource k;
  k.localSizeX = kLocalSize;
  k.usesFloat16 = prec == Precision::fp16;
  k.label = label;
  if (api == Api::opengl && !isGlsl(lang))
    throw UserError("the opengl backend runs GLSL and GLSL ES only; use --lang glsl or glsl-es");
  rejectEntryPoints(includeText, shown);
  // glslang for every api: its errors are located, and the ABI is read from the SPIR-V.
  std::vector<uint32_t> words;
  std::vector<std::pair<std::string, std::string>> nested;
  compileUserKernel(includeText, lang, prec, label, includeName, shown, origin, words, nested);
  enforceAbi(words, lang, prec, includeText, shown, nested);
  if (api != Api::opengl) {
    k.spirv = std::move(words);
    return k;
  }
  pasteForGl(checkKernelSource(lang, prec, api, includeName), includeText, includeName, shown, origin, k);
  return k;
}

backends::KernelSource buildGlFragmentCheckKernel(const std::string& includeText, Language lang, Precision prec,
                                                  const std::string& label, const IncludeOrigin* origin) {
  if (lang != Language::glsl_es)
    throw UserError("the opengl backend's fragment stage runs GLSL ES; use --lang glsl-es, or --backend vulkan for " +
                    std::string(name(lang)));
  // The compute kernel first: glslang locates the include's errors and checks its ABI.
  backends::KernelSource k = buildCheckKernel(includeText, lang, prec, Api::opengl, label, origin);
  const std::string includeName = conformance::includeName(lang);
  k.label = label + " [fragment]";
  k.fragment = true;
  pasteForGl(fragmentCheckSource(lang, prec, includeName), includeText, includeName,
             origin ? origin->path : includeName, origin, k);
  return k;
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
  const std::string includeName = conformance::includeName(lang);
  if (lang == Language::glsl_es)
    throw UserError("GLSL ES's fragment stage runs on the opengl backend's ES context; use --backend opengl");
  if (lang == Language::wgsl) throw UserError("the fragment path takes GLSL and HLSL; wgsl runs as a compute kernel");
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
  g.pushBytes = sizeof(backends::FragmentPushConstants);
  g.usesFloat16 = prec == Precision::fp16;
  g.label = req.label;
  return g;
}

const char* name(Stage stage) {
  switch (stage) {
    case Stage::compute: return "compute";
    case Stage::fragment: return "fragment";
    case Stage::vertex: return "vertex";
  }
  return "?";
}

}  // namespace brdfgen::conformance
