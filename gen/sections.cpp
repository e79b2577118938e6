#include "gen/sections.h"

#include <string>
#include <vector>

#include "model/error.h"

namespace brdfgen {

std::string expandSections(std::string_view text, const std::function<bool(std::string_view)>& isOn,
                           const std::function<std::string(std::string_view)>& valueOf,
                           const std::function<std::string(std::string_view, std::string_view)>& finish) {
  std::string out;
  std::vector<bool> keep{true};
  std::vector<std::pair<std::string, int>> open;  // the open sections' names and lines
  size_t pos = 0;
  int lineNo = 0;
  auto bad = [&](const std::string& what) {
    throw UserError("template line " + std::to_string(lineNo) + ": " + what + "; fix the template");
  };
  while (pos < text.size()) {
    ++lineNo;
    const size_t end = text.find('\n', pos);
    const std::string_view line = text.substr(pos, end == text.npos ? text.npos : end - pos + 1);
    pos = end == text.npos ? text.size() : end + 1;
    if (line.starts_with("{{#") || line.starts_with("{{^")) {
      const size_t close = line.find("}}");
      if (close == line.npos) bad("a section tag without its closing }}");
      const std::string_view name = line.substr(3, close - 3);
      const bool on = isOn(name);
      keep.push_back(keep.back() && (line[2] == '#' ? on : !on));
      open.emplace_back(std::string(name), lineNo);
      continue;
    }
    if (line.starts_with("{{/")) {
      if (keep.size() == 1) bad("{{/...}} closes a section that was never opened");
      const size_t close = line.find("}}");
      const std::string_view name = close == line.npos ? line.substr(3) : line.substr(3, close - 3);
      if (name != open.back().first)
        bad("{{/" + std::string(name) + "}} closes the section " + open.back().first + " opened at line " +
            std::to_string(open.back().second));
      keep.pop_back();
      open.pop_back();
      continue;
    }
    if (!keep.back()) continue;
    std::string expanded;
    size_t at = 0;
    while (true) {
      const size_t open = line.find("{{", at);
      if (open == line.npos) {
        expanded += line.substr(at);
        break;
      }
      const size_t close = line.find("}}", open + 2);
      if (close == line.npos) bad("{{ without its closing }}");
      expanded += line.substr(at, open - at);
      expanded += valueOf(line.substr(open + 2, close - open - 2));
      at = close + 2;
    }
    out += finish(expanded, line);
  }
  if (!open.empty()) {
    lineNo = open.back().second;
    bad("the section " + open.back().first + " is never closed");
  }
  return out;
}

}  // namespace brdfgen
