#include "conformance/kernel/wgsl_kernel.h"

#include <fmt/format.h>

#include <algorithm>
#include <regex>

#include "conformance/backends/wgsl/naga.h"
#include "conformance/kernel/include_scan.h"
#include "gen/compiler.h"
#include "model/error.h"

namespace brdfgen::conformance {

namespace {

// The text with comments blanked (WGSL's block comments nest), newlines kept.
std::string withoutWgslComments(const std::string& t) {
  std::string out = t;
  for (size_t i = 0; i < out.size();) {
    if (out.compare(i, 2, "//") == 0) {
      while (i < out.size() && out[i] != '\n') out[i++] = ' ';
    } else if (out.compare(i, 2, "/*") == 0) {
      int depth = 0;
      do {
        if (out.compare(i, 2, "/*") == 0) {
          ++depth;
          out[i] = out[i + 1] = ' ';
          i += 2;
        } else if (out.compare(i, 2, "*/") == 0) {
          --depth;
          out[i] = out[i + 1] = ' ';
          i += 2;
        } else {
          if (out[i] != '\n') out[i] = ' ';
          ++i;
        }
      } while (depth > 0 && i < out.size());
    } else {
      ++i;
    }
  }
  return out;
}

int lineCount(const std::string& t) {
  return static_cast<int>(std::count(t.begin(), t.end(), '\n')) + (t.empty() || t.back() == '\n' ? 0 : 1);
}

// What an include may not declare: the kernel's interface is the kernel's (backend.h's ABI).
void rejectInterface(const std::string& text, const std::string& shown) {
  const std::string code = withoutWgslComments(text);
  struct Rule {
    std::regex pattern;
    const char* what;
  };
  static const Rule rules[] = {
      {std::regex(R"(@\s*(group|binding)\b)"), "a resource binding (@group/@binding)"},
      {std::regex(R"(@\s*(compute|vertex|fragment|workgroup_size)\b)"), "an entry point"},
      {std::regex(R"(\bvar\s*<\s*(storage|uniform|workgroup|immediate|push_constant|handle))"),
       "a variable in a shader-interface address space"},
      {std::regex(R"((^|\n)\s*override\b)"), "a pipeline-overridable constant (override)"},
      {std::regex(R"(\bfn\s+main\s*\()"), "fn main(); the check kernel (and the engine's shader) has its own"},
  };
  for (const Rule& r : rules) {
    std::smatch m;
    if (std::regex_search(code, m, r.pattern)) {
      const size_t at = static_cast<size_t>(m.position(0)) + (m.str(0).front() == '\n' ? 1 : 0);
      throw UserError(
          fmt::format("{}:{}: the include declares {}; an include defines functions and constants only "
                      "(the kernel ABI: brdf_direct's arguments in, its result out): remove it",
                      shown, lineAt(code, at), r.what));
    }
  }
}

}  // namespace

std::string wordWgslError(const backends::KernelSource& k, int line, int column, const std::string& message) {
  const std::string& shown = k.sourceNames.size() > 1 ? k.sourceNames[1] : k.label;
  if (line >= 1 && line <= static_cast<int>(k.wgslIncludeLines))
    return fmt::format("{}:{}:{}: {}", shown, line, column, message);
  if (message.find("brdf_direct") != std::string::npos)
    return fmt::format(
        "{} defines no {}; the check kernel calls it with these types (wgsl, {}): define it with this "
        "signature ({})",
        shown, entryPointSignature(Language::wgsl, k.usesFloat16 ? Precision::fp16 : Precision::fp32),
        k.usesFloat16 ? "fp16" : "fp32", message);
  return fmt::format(
      "{}: the kernel after the include does not compile (kernel line {}): {} (does the include use a "
      "kernel name: brdf_in, brdf_out, brdf_push, brdf_load3, BrdfPush, main{}?)",
      shown, line - static_cast<int>(k.wgslIncludeLines), message,
      k.usesFloat16 ? "; an fp16 include begins with `enable f16;`" : "");
}

backends::KernelSource buildWgslCheckKernel(const std::string& includeText, Precision prec, Api api,
                                            const std::string& label, const std::string& shown) {
  if (api != Api::vulkan && api != Api::dawn)
    throw UserError("WGSL runs on --backend dawn (Tint) or --backend naga / vulkan (naga to SPIR-V); not on this one");
  rejectInterface(includeText, shown);
  backends::KernelSource k;
  k.localSizeX = kLocalSize;
  k.usesFloat16 = prec == Precision::fp16;
  k.label = label;
  k.sourceNames = {label, shown};
  std::string module = includeText;
  if (!module.empty() && module.back() != '\n') module += '\n';
  k.wgslIncludeLines = static_cast<uint32_t>(lineCount(includeText));
  module += checkKernelSource(Language::wgsl, prec, api, includeName(Language::wgsl));
  if (api == Api::dawn) {
    k.wgsl = std::move(module);
    return k;
  }
  const backends::wgsl::NagaResult r = backends::wgsl::nagaSpirv(module);
  if (!r.ok) throw UserError(wordWgslError(k, r.line, r.column, r.message));
  validate(r.words, label + " (naga)");
  k.spirv = r.words;
  return k;
}

}  // namespace brdfgen::conformance
