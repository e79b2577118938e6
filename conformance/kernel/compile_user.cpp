#include "conformance/kernel/compile_user.h"

#include <fmt/format.h>

#include <regex>

#include "conformance/kernel/abi.h"
#include "conformance/kernel/include_scan.h"
#include "model/error.h"

namespace brdfgen::conformance {
namespace {

// glslang's HLSL front end types several intrinsics as float on half arguments (dot,
// saturate, lerp, clamp, max, min, pow, sqrt, length, normalize ...): the fp16 include then
// fails on a conversion or an overload. Say so instead of glslang's raw message.
bool looksLikeHlslHalfTyping(const std::string& message) {
  for (const char* m : {"cannot convert", "no matching overloaded function", "ambiguous", "can't convert"})
    if (message.find(m) != std::string::npos) return true;
  return false;
}

// glslang's HLSL front end with 16-bit types converts no int literal to a 16-bit type in a cast
// or constructor: (Struct)0, DXC's idiom for a zeroed struct, fails on the struct's half members
// with the same "can't convert" as the float-returning intrinsics, whose hint would point the
// wrong way. The hint for the cast on `code`'s line, "" when it has none.
std::string hlslHalfZeroCastHint(const std::string& code) {
  static const std::regex cast(R"(\(\s*([A-Za-z_]\w*)\s*\)\s*0+(?![\w.]))");
  static const std::regex builtin(R"(^(half|float16_t|min16float|float|double|int|uint|bool)[1-4]?(x[1-4])?$)");
  std::smatch m;
  if (!std::regex_search(code, m, cast)) return "";
  const std::string type = m[1].str();
  if (std::regex_match(type, builtin))
    return fmt::format(
        ": glslang's HLSL front end converts no int literal to a 16-bit type: write ({})0.0, with a float literal "
        "(docs/backends.md)",
        type);
  return fmt::format(
      ": glslang's HLSL front end cannot build a struct with 16-bit members from the int 0 (({})0, which DXC "
      "accepts): declare it without an initializer and set each member from float literals (s.m = half3(0.0, 0.0, "
      "0.0); s.k = (half)0.0; docs/backends.md)",
      type);
}

}  // namespace

CompileRequest kernelRequest(const std::string& includeText, Language lang, Precision prec, const std::string& label,
                             const std::string& includeName) {
  CompileRequest req;
  req.lang = lang;
  req.source = checkKernelSource(lang, prec, Api::vulkan, includeName);
  req.label = label;
  req.includes[includeName] = includeText;
  // fp32 HLSL as DXC compiles it by default: min16float/half are 32-bit, relaxed precision.
  req.hlsl16BitTypes = prec == Precision::fp16;
  return req;
}

void compileUserKernel(const std::string& includeText, Language lang, Precision prec, const std::string& label,
                       const std::string& includeName, const std::string& shown, const IncludeOrigin* origin,
                       std::vector<uint32_t>& words, std::vector<std::pair<std::string, std::string>>& nested) {
  CompileRequest req = kernelRequest(includeText, lang, prec, label, includeName);
  req.userFile = CompileRequest::UserFile{includeName, shown, origin ? origin->dirs : std::vector<std::string>{}};
  try {
    auto module = compile(req);
    words = std::move(module.words);
    nested = std::move(module.nestedFiles);
  } catch (const CompileError& e) {
    if (e.file == label || e.file.empty()) {
      // glslang's linker: the kernel's push constant block plus the include's.
      if (e.message.find("push_constant") != std::string::npos) {
        const std::string code = withoutComments(includeText);
        const size_t at = findWord(code, "push_constant");
        throw UserError(
            fmt::format("{}{}: the include declares a push constant block; an include may declare no "
                        "resource, push constant, input or output (the kernel ABI): remove it",
                        shown, at == std::string::npos ? "" : ":" + std::to_string(lineAt(code, at))));
      }
      if (e.message.find("brdf_direct") != std::string::npos)
        throw UserError(shown + " defines no " + entryPointSignature(lang, prec) +
                        "; the check kernel calls it with these types (" + std::string(name(lang)) + ", " +
                        std::string(name(prec)) + "): define it with this signature (" + e.message + ")");
      throw UserError(shown + ": the kernel after the include does not compile: " + e.message +
                      " (is a brace or #if left open at the end of the include, or does it use a kernel name: "
                      "brdf_in, brdf_out, brdf_push, brdf_load3?)");
    }
    if (lang == Language::hlsl && prec == Precision::fp16 && e.file == shown && looksLikeHlslHalfTyping(e.message))
      if (const std::string hint = hlslHalfZeroCastHint(lineOf(withoutComments(includeText), e.line)); !hint.empty())
        throw UserError(e.file + ":" + std::to_string(e.line) + ": " + e.message + hint);
    if (lang == Language::hlsl && prec == Precision::fp16 && looksLikeHlslHalfTyping(e.message))
      throw UserError(e.file + ":" + std::to_string(e.line) + ": " + e.message +
                      ": glslang's HLSL front end returns float from dot, saturate, lerp, clamp, max, min, pow, "
                      "sqrt, length and normalize on half arguments: cast the result ((half)dot(a, b)) or write "
                      "the operation in half (as brdfgen's brdf_dot/brdf_saturate helpers do; docs/backends.md)");
    throw;
  }
}

}  // namespace brdfgen::conformance
