// The include pasted into a GL kernel's text: the GL driver has no #include, so the user's file
// and its nested #include files are expanded in place between #line directives, and the
// driver's errors name the user's files and lines (backends::kPastedLineBase).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "gen/include_file.h"

namespace brdfgen::conformance {

// `text` (source-string number `source`, shown as `shown`) with every nested #include "x"
// expanded through `resolver`; each expanded file's path is appended to `names`.
std::string expandForGl(const std::string& text, IncludeResolver& resolver, int depth, size_t source,
                        std::vector<std::string>& names, const std::string& shown);

}  // namespace brdfgen::conformance
