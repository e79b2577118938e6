#include "conformance/kernel/include_abi.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <mutex>

#include "conformance/kernel/abi.h"
#include "conformance/kernel/compile_user.h"
#include "conformance/kernel/include_scan.h"
#include "gen/compiler.h"
#include "model/error.h"

namespace brdfgen::conformance {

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

namespace {

// A stand-in include with the entry point only: what the kernel declares by itself.
std::string stubInclude(Language lang, Precision prec) {
  const Syntax s(lang, prec);
  return s.prelude() + entryPointSignature(lang, prec) + " { return n; }\n";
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

}  // namespace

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

}  // namespace brdfgen::conformance
