#include "conformance/kernel/gl_paste.h"

#include <fmt/format.h>

#include "conformance/backends/backend.h"
#include "conformance/kernel/include_scan.h"
#include "model/error.h"

namespace brdfgen::conformance {

namespace {

std::string lineDirective(size_t source, int line) {
  return fmt::format("#line {} {}\n", source * backends::kPastedLineBase + static_cast<unsigned>(line), source);
}

}  // namespace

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

}  // namespace brdfgen::conformance
