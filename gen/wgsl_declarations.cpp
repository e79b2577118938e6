#include "gen/wgsl_declarations.h"

#include <regex>
#include <stdexcept>
#include <vector>

namespace brdfgen {

namespace {

// A neutral type: real, real2, real3, real4 (vocabulary.def's type rows).
const char* const kType = R"((real[234]?))";

// `a: T` for each `T a` of a parameter list.
std::string parameters(const std::string& list, const std::string& line) {
  static const std::regex param(std::string(R"(^\s*)") + kType + R"(\s+(\w+)\s*$)");
  std::string out;
  size_t start = 0;
  while (start <= list.size()) {
    size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    const std::string one = list.substr(start, comma - start);
    if (one.find_first_not_of(" \t") != std::string::npos) {
      std::smatch m;
      if (!std::regex_match(one, m, param))
        throw std::logic_error(
            "WGSL: a template parameter brdfgen cannot declare in WGSL (out parameters have no "
            "WGSL form here): " +
            line);
      if (!out.empty()) out += ", ";
      out += m[2].str() + ": " + m[1].str();
    }
    start = comma + 1;
  }
  return out;
}

bool assignedAgain(std::string_view text, const std::string& name) {
  const std::regex again(R"((^|\n)\s*)" + name + R"(\s*[-+*/]?=[^=])");
  return std::regex_search(text.begin(), text.end(), again);
}

}  // namespace

std::string wgslDeclarations(std::string_view text) {
  static const std::regex function(std::string(R"(^(\s*))") + kType + R"(\s+(\w+)\s*\(([^()]*)\)\s*(\{.*)?$)");
  static const std::regex local(std::string(R"(^(\s*))") + kType + R"(\s+(\w+)\s*=(.*)$)");
  static const std::regex bare(std::string(R"(^(\s*))") + kType + R"(\s+(\w+)\s*;\s*$)");
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    const bool last = end == std::string_view::npos;
    if (last) end = text.size();
    const std::string line(text.substr(start, end - start));
    const size_t first = line.find_first_not_of(" \t");
    std::smatch m;
    if (first != std::string::npos && line[first] == '#')
      throw std::logic_error("WGSL has no preprocessor: a template line brdfgen cannot emit in WGSL: " + line);
    if (first != std::string::npos && line.compare(first, 2, "//") == 0) {
      out += line;
    } else if (std::regex_match(line, m, function)) {
      out += m[1].str() + "fn " + m[3].str() + "(" + parameters(m[4].str(), line) + ") -> " + m[2].str();
      if (m[5].matched) out += " " + m[5].str();
    } else if (std::regex_match(line, m, local)) {
      const bool mutated = assignedAgain(text.substr(end), m[3].str());
      out += m[1].str() + (mutated ? "var " : "let ") + m[3].str() + ": " + m[2].str() + " =" + m[4].str();
    } else if (std::regex_match(line, m, bare)) {
      out += m[1].str() + "var " + m[3].str() + ": " + m[2].str() + ";";
    } else {
      out += line;
    }
    if (!last) out += '\n';
    start = end + 1;
  }
  return out;
}

}  // namespace brdfgen
