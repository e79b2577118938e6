#include "conformance/kernel/include_scan.h"

#include <algorithm>
#include <cctype>

namespace brdfgen::conformance {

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

namespace {
bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
}  // namespace

int lineAt(const std::string& t, size_t at) {
  return 1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

size_t findWordFrom(const std::string& code, const std::string& word, size_t from, const std::string& then) {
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
size_t findWord(const std::string& code, const std::string& word, const std::string& then) {
  return findWordFrom(code, word, 0, then);
}

std::string lineOf(const std::string& text, int line) {
  size_t at = 0;
  for (int k = 1; k < line && at != std::string::npos; ++k) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  if (at == std::string::npos || line < 1) return "";
  return text.substr(at, text.find('\n', at) - at);
}

}  // namespace brdfgen::conformance
