#include "cli/pipeline_index.h"

namespace brdfgen::cli {

std::optional<IndexEntries> parseIndex(std::string_view text, const std::string& header, std::string& why) {
  size_t at = 0;
  auto nextLine = [&](std::string_view& line) {
    if (at >= text.size()) return false;
    const size_t end = text.find('\n', at);
    line = text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
    at = end == std::string_view::npos ? text.size() : end + 1;
    return true;
  };
  std::string_view first, line;
  if (!nextLine(first) || first != header) {
    why = first.starts_with(kIndexMagic) ? "it was written by another brdfgen version or for another device"
                                         : "not a brdfgen pipeline index";
    return std::nullopt;
  }
  IndexEntries entries;
  while (nextLine(line)) {
    const size_t tab = line.find('\t');
    if (tab == std::string_view::npos || line.find('\t', tab + 1) != std::string_view::npos) {
      why = "a malformed line";
      return std::nullopt;
    }
    entries.insert({std::string(line.substr(0, tab)), std::string(line.substr(tab + 1))});
  }
  return entries;
}

std::string formatIndex(const std::string& header, const IndexEntries& entries) {
  std::string text = header + "\n";
  for (const auto& [target, key] : entries) text += target + "\t" + key + "\n";
  return text;
}

}  // namespace brdfgen::cli
