#include "conformance/kernel.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>
#include <regex>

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

namespace {

// The include's text with comments and "strings" (#include names) blanked, newlines
// kept, for scanning declarations.
std::string withoutComments(const std::string& t) {
  std::string out = t;
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i] == '"') {
      for (++i; i < out.size() && out[i] != '"' && out[i] != '\n'; ++i) out[i] = ' ';
    } else if (out.compare(i, 2, "//") == 0) {
      while (i < out.size() && out[i] != '\n') out[i++] = ' ';
    } else if (out.compare(i, 2, "/*") == 0) {
      const size_t end = out.find("*/", i + 2);
      const size_t stop = end == std::string::npos ? out.size() : end + 2;
      for (; i < stop; ++i)
        if (out[i] != '\n') out[i] = ' ';
      --i;
    }
  }
  return out;
}

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

int lineAt(const std::string& t, size_t at) {
  return 1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// Where `word` first occurs as a whole word at or after `from`, followed (after blanks) by
// `then` when given.
size_t findWordFrom(const std::string& code, const std::string& word, size_t from, const std::string& then = "") {
  for (size_t at = code.find(word, from); at != std::string::npos; at = code.find(word, at + 1)) {
    if (at > 0 && isWordChar(code[at - 1])) continue;
    size_t end = at + word.size();
    if (end < code.size() && isWordChar(code[end])) continue;
    if (!then.empty()) {
      while (end < code.size() && std::isspace(static_cast<unsigned char>(code[end]))) ++end;
      if (code.compare(end, then.size(), then) != 0) continue;
    }
    return at;
  }
  return std::string::npos;
}
size_t findWord(const std::string& code, const std::string& word, const std::string& then = "") {
  return findWordFrom(code, word, 0, then);
}

// An include that brings its own entry point: main(), or an HLSL entry point attribute.
void rejectEntryPoints(const std::string& text, const std::string& shown) {
  const std::string code = withoutComments(text);
  if (const size_t at = findWord(code, "main", "("); at != std::string::npos)
    throw UserError(
        fmt::format("{}:{}: the include defines main(); the check kernel (and the engine's "
                    "shader) has its own: remove it",
                    shown, lineAt(code, at)));
  for (const char* attr : {"numthreads", "shader"})
    if (const size_t at = findWord(code, attr, "("); at != std::string::npos && at > 0 &&
                                                     code.find_last_not_of(" \t", at - 1) != std::string::npos &&
                                                     code[code.find_last_not_of(" \t", at - 1)] == '[')
      throw UserError(
          fmt::format("{}:{}: the include declares an entry point ([{}(...)]); an include "
                      "defines functions only: remove it",
                      shown, lineAt(code, at), attr));
}

// A stand-in include with the entry point only: what the kernel declares by itself.
std::string stubInclude(Language lang, Precision prec) {
  const Syntax s(lang, prec);
  return s.prelude() + entryPointSignature(lang, prec) + " { return n; }\n";
}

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

// The kernel's own interface (buffers, push constants, the invocation id): compiled once
// per target with the stub include.
const ModuleInterface& kernelInterface(Language lang, Precision prec) {
  static std::mutex mutex;
  static std::map<std::pair<Language, Precision>, ModuleInterface> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find({lang, prec});
  if (it == cache.end()) {
    const std::string name = includeName(lang);
    const auto words = compile(kernelRequest(stubInclude(lang, prec), lang, prec, "check kernel", name)).words;
    it = cache.emplace(std::make_pair(lang, prec), moduleInterface(words)).first;
  }
  return it->second;
}

std::string describeStorage(const std::string& sc) {
  if (sc == "Uniform" || sc == "StorageBuffer") return "a buffer or uniform block";
  if (sc == "UniformConstant") return "a uniform (sampler, image or texture)";
  if (sc == "PushConstant") return "a push constant block";
  if (sc == "Input") return "a shader input";
  if (sc == "Output") return "a shader output";
  if (sc == "Workgroup") return "shared (workgroup) memory";
  return "a variable of storage class " + sc;
}

// Every interface variable the kernel does not declare itself is the include's.
void enforceAbi(const std::vector<uint32_t>& words, Language lang, Precision prec, const std::string& text,
                const std::string& shown, const std::vector<std::pair<std::string, std::string>>& nested) {
  const ModuleInterface& mine = kernelInterface(lang, prec);
  const ModuleInterface got = moduleInterface(words);
  if (got.entryPoints.size() > mine.entryPoints.size())
    throw UserError(shown +
                    ": the include declares an entry point of its own; an include defines "
                    "functions only: remove it");
  std::vector<InterfaceVariable> expected = mine.variables;
  const std::string code = withoutComments(text);
  for (const auto& v : got.variables) {
    auto same = std::find(expected.begin(), expected.end(), v);
    if (same != expected.end()) {
      expected.erase(same);
      continue;
    }
    // Locate it: the variable's name, else (HLSL globals in $Global, nameless blocks) a
    // member's, in the user's file, then in its nested includes.
    std::string shownName = v.name, where = shown;
    std::vector<std::pair<std::string, std::string>> files = {{shown, code}};
    for (const auto& [path, t] : nested) files.emplace_back(path, withoutComments(t));
    // First pass: an occurrence on a line that declares storage; second: any occurrence.
    bool found = false;
    for (int pass = 0; pass < 2 && !found; ++pass)
      for (const auto& file : files) {
        const std::string& path = file.first;  // not a structured binding: clang 14 cannot capture one
        const std::string& c = file.second;
        auto accept = [&](size_t at) {
          if (pass == 1) return true;
          const size_t b = c.rfind('\n', at), e = c.find('\n', at);
          const std::string line =
              c.substr(b == std::string::npos ? 0 : b + 1,
                       e == std::string::npos ? std::string::npos : e - (b == std::string::npos ? 0 : b + 1));
          for (const char* kw : {"uniform", "buffer", "shared", "in", "out", "push_constant", "cbuffer", "tbuffer",
                                 "groupshared", "Buffer", "Texture", "Sampler", "sampler", "image"})
            if (line.find(kw) != std::string::npos && findWord(line, kw) != std::string::npos) return true;
          return line.find("Texture") != std::string::npos || line.find("Buffer<") != std::string::npos;
        };
        size_t at = std::string::npos;
        auto search = [&](const std::string& word) {
          for (size_t from = 0; (from = findWordFrom(c, word, from)) != std::string::npos; ++from)
            if (accept(from)) return from;
          return std::string::npos;
        };
        if (!v.name.empty() && v.name[0] != '$') at = search(v.name);
        for (size_t m = 0; at == std::string::npos && m < v.memberNames.size(); ++m)
          if (!v.memberNames[m].empty() && (at = search(v.memberNames[m])) != std::string::npos)
            shownName = v.memberNames[m];
        if (at != std::string::npos) {
          where = fmt::format("{}:{}", path, lineAt(c, at));
          found = true;
          break;
        }
      }
    if (!found && (shownName.empty() || shownName[0] == '$'))
      shownName = v.memberNames.empty() ? v.name : v.memberNames.front();
    const bool hlslGlobal = lang == Language::hlsl && v.name.rfind("$Global", 0) == 0;
    throw UserError(
        fmt::format("{}: the include declares {} '{}'; an include may declare no resource, push constant, input or "
                    "output (the kernel ABI: brdf_direct's arguments in, its result out){}",
                    where, hlslGlobal ? "a uniform (an HLSL global without static)" : describeStorage(v.storageClass),
                    shownName, hlslGlobal ? ": make it static const" : ": remove it"));
  }
}

// glslang's HLSL front end types several intrinsics as float on half arguments (dot,
// saturate, lerp, clamp, max, min, pow, sqrt, length, normalize ...): the fp16 include then
// fails on a conversion or an overload. Say so instead of glslang's raw message.
bool looksLikeHlslHalfTyping(const std::string& message) {
  for (const char* m : {"cannot convert", "no matching overloaded function", "ambiguous", "can't convert"})
    if (message.find(m) != std::string::npos) return true;
  return false;
}

// Line `line` (1-based) of `text`, "" past its end.
std::string lineOf(const std::string& text, int line) {
  size_t at = 0;
  for (int k = 1; k < line && at != std::string::npos; ++k) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  if (at == std::string::npos || line < 1) return "";
  return text.substr(at, text.find('\n', at) - at);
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

// The user's text with its nested #include "x" expanded in place, each file between #line
// directives naming its source-string number (names[n]), for the GL driver, which has no
// #include. `line0` is the kernel line after the include.
std::string lineDirective(size_t source, int line) {
  return fmt::format("#line {} {}\n", source * backends::kPastedLineBase + static_cast<unsigned>(line), source);
}

std::string expandForGl(const std::string& text, IncludeResolver& resolver, int depth, size_t source,
                        std::vector<std::string>& names, const std::string& shown) {
  std::string out = lineDirective(source, 1);
  size_t start = 0;
  int line = 1;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    const bool last = end == std::string::npos;
    if (last) end = text.size();
    const std::string ln = text.substr(start, end - start);
    size_t i = ln.find_first_not_of(" \t");
    bool expanded = false;
    if (i != std::string::npos && ln[i] == '#') {
      i = ln.find_first_not_of(" \t", i + 1);
      if (i != std::string::npos && ln.compare(i, 7, "include") == 0) {
        const size_t q = ln.find_first_of("\"<", i + 7);
        const size_t e = q == std::string::npos ? q : ln.find_first_of("\">", q + 1);
        if (e == std::string::npos) throw UserError(fmt::format("{}:{}: malformed #include", shown, line));
        const std::string inc = ln.substr(q + 1, e - q - 1);
        auto r = resolver.resolve(inc, depth + 1);
        if (!r.error.empty()) throw UserError(fmt::format("{}:{}: {}", shown, line, r.error));
        if (names.size() >= backends::kMaxPastedFiles)
          throw UserError(
              fmt::format("{}:{}: more than {} #include files in all", shown, line, backends::kMaxPastedFiles - 2));
        const size_t child = names.size();
        names.push_back(r.path);
        out += expandForGl(r.text, resolver, depth + 1, child, names, r.path);
        out += "\n" + lineDirective(source, line + 1);
        expanded = true;
      }
    }
    if (!expanded) out += ln + (last ? "" : "\n");
    if (last) break;
    start = end + 1;
    ++line;
  }
  return out;
}

}  // namespace

namespace {

// `source` with the include (its nested includes expanded) in place of its #include line, between
// #line directives naming the include's lines, as k.glsl for the GL driver.
void pasteForGl(std::string source, const std::string& includeText, const std::string& includeName,
                const std::string& shown, const IncludeOrigin* origin, backends::KernelSource& k) {
  const std::string directive = "#include \"" + includeName + "\"\n";
  const size_t at = source.find(directive);
  const int after = lineAt(source, at) + 1;  // the kernel's line after the directive
  IncludeResolver resolver(shown, origin ? origin->dirs : std::vector<std::string>{});
  k.sourceNames = {k.label, shown};
  std::string pasted = expandForGl(includeText, resolver, 0, 1, k.sourceNames, shown);
  pasted += fmt::format("\n#line {} 0\n", after);
  source.replace(at, directive.size(), pasted);
  k.glsl = std::move(source);
}

}  // namespace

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
  g.pushBytes = 16;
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
