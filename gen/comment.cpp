#include "gen/comment.h"

#include <cstdio>

namespace brdfgen {

std::string commentSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const unsigned char c : text) {
    if (c < 0x20 || c == 0x7f || c == '\\') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string lineComment(std::string_view text) { return "// " + commentSafe(text) + "\n"; }

}  // namespace brdfgen
