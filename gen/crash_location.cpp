#include "gen/crash_location.h"

#include <fmt/format.h>

#include <cctype>
#include <map>
#include <regex>
#include <vector>

namespace brdfgen {
namespace {

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(std::move(line));
    start = end + 1;
  }
  return out;
}

// The text's lines with comments and string literals blanked (a brace or a #define in a comment
// is not code); a block comment's lines stay, blank, so that line numbers hold.
std::vector<std::string> codeLinesOf(const std::string& text) {
  std::vector<std::string> out = linesOf(text);
  bool block = false;
  for (std::string& line : out) {
    std::string code;
    for (size_t i = 0; i < line.size(); ++i) {
      if (block) {
        if (line.compare(i, 2, "*/") == 0) block = false, ++i;
        continue;
      }
      if (line.compare(i, 2, "//") == 0) break;
      if (line.compare(i, 2, "/*") == 0) {
        block = true, ++i;
        code += ' ';
        continue;
      }
      if (line[i] == '"') {
        const size_t end = line.find('"', i + 1);
        code += "\"\"";
        if (end == std::string::npos) break;
        i = end;
        continue;
      }
      code += line[i];
    }
    line = std::move(code);
  }
  return out;
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// The directive of a preprocessor line ("if", "define", ...), "" for code.
std::string directiveOf(const std::string& code) {
  const std::string t = trimmed(code);
  if (t.empty() || t[0] != '#') return "";
  size_t i = t.find_first_not_of(" \t", 1);
  if (i == std::string::npos) return "";
  size_t e = i;
  while (e < t.size() && std::isalpha(static_cast<unsigned char>(t[e]))) ++e;
  return t.substr(i, e - i);
}

struct Macro {
  size_t line;
  std::string body;
};

// The object-like and function-like macros #defined before line `before` (1-based).
std::map<std::string, Macro> macrosBefore(const std::vector<std::string>& code, size_t before) {
  static const std::regex define(R"(^\s*#\s*define\s+([A-Za-z_]\w*)(\([^)]*\))?\s*(.*)$)");
  std::map<std::string, Macro> out;
  for (size_t k = 0; k + 1 < before && k < code.size(); ++k) {
    std::smatch m;
    if (std::regex_match(code[k], m, define)) out[m[1].str()] = {k + 1, trimmed(m[3].str())};
  }
  return out;
}

// A line that declares a function (its parameters) or a struct: where the fuzzer's crashes in
// glslang's parser were (acceptParameterDeclaration), and where "check the declaration syntax"
// is a hint that points the right way.
bool declaresFunctionOrStruct(const std::string& code) {
  static const std::regex function(
      R"(^\s*((static|inline|precise|export)\s+)*[A-Za-z_]\w*(<[^>]*>)?\s+([A-Za-z_]\w*)\s*\()");
  static const std::regex structure(R"(^\s*struct\b)");
  std::smatch m;
  if (std::regex_search(code, m, structure)) return true;
  if (!std::regex_search(code, m, function)) return false;
  const std::string word = trimmed(code).substr(0, trimmed(code).find_first_of(" \t"));
  for (const char* statement : {"return", "else", "case", "do"})
    if (word == statement) return false;
  return true;
}

}  // namespace

size_t lineCount(const std::string& text) { return linesOf(text).size(); }

std::string includePrefix(const std::string& text, size_t lines, bool closed) {
  const std::vector<std::string> all = linesOf(text), code = codeLinesOf(text);
  std::string out;
  int braces = 0, conditionals = 0;
  for (size_t k = 0; k < lines && k < all.size(); ++k) {
    out += all[k] + "\n";
    const std::string d = directiveOf(code[k]);
    if (d == "if" || d == "ifdef" || d == "ifndef") ++conditionals;
    if (d == "endif" && conditionals > 0) --conditionals;
    if (!d.empty()) continue;
    for (char c : code[k]) {
      if (c == '{') ++braces;
      if (c == '}' && braces > 0) --braces;
    }
  }
  if (!closed) return out;
  for (int b = 0; b < braces; ++b) out += "}\n";
  for (int c = 0; c < conditionals; ++c) out += "#endif\n";
  return out;
}

size_t firstCrashingLine(const std::string& text, const std::function<bool(const std::string&)>& crashes) {
  const size_t n = lineCount(text);
  auto probe = [&](size_t k) {
    return crashes(includePrefix(text, k, false)) || crashes(includePrefix(text, k, true));
  };
  if (n == 0 || !probe(n)) return 0;
  size_t lo = 0, hi = n;  // the lo-line prefix does not crash, the hi-line one does
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    (probe(mid) ? hi : lo) = mid;
  }
  return hi;
}

std::string crashMessage(const std::string& file, const std::string& text, size_t line, const std::string& how) {
  const std::vector<std::string> code = codeLinesOf(text);
  if (line == 0 || line > code.size())
    return fmt::format(
        "{}: glslang crashed compiling this include ({}; a glslang bug): no part of it crashes alone, so no line "
        "can be named; simplify the include until it compiles",
        file, how);
  const std::string where = fmt::format("{}:{}", file, line);
  const std::string& c = code[line - 1];
  if (directiveOf(c) == "include")
    return fmt::format(
        "{}: glslang crashed compiling the file this line includes ({}; a glslang bug, not an error in your code): "
        "check that file alone to locate it",
        where, how);
  if (declaresFunctionOrStruct(c))
    return fmt::format(
        "{}: glslang crashed compiling this line ({}; a glslang bug, here on a declaration): check the declaration "
        "syntax, e.g. of function parameters",
        where, how);
  std::string macro;
  const auto macros = macrosBefore(code, line);
  static const std::regex identifier(R"([A-Za-z_]\w*)");
  for (std::sregex_iterator it(c.begin(), c.end(), identifier), end; it != end && macro.empty(); ++it)
    if (auto m = macros.find(it->str()); m != macros.end())
      macro = fmt::format(", which uses the macro {} ({}:{}: {})", m->first, file, m->second.line, m->second.body);
  return fmt::format(
      "{}: glslang crashed compiling this line (a glslang bug, not an error in your code); rewrite this "
      "expression{} (glslang: {})",
      where, macro, how);
}

}  // namespace brdfgen
