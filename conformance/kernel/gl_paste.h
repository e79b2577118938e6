// The include pasted into a GL kernel's text: the GL driver has no #include, so the user's file
// and its nested #include files are expanded in place between #line directives, and the
// driver's errors name the user's files and lines (backends::kPastedLineBase).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/variant_under_test.h"
#include "gen/include_file.h"

namespace brdfgen::conformance {

// `text` (source-string number `source`, shown as `shown`) with every nested #include "x"
// expanded through `resolver`; each expanded file's path is appended to `names`.
std::string expandForGl(const std::string& text, IncludeResolver& resolver, int depth, size_t source,
                        std::vector<std::string>& names, const std::string& shown);

// `source` with the include (its nested includes expanded) in place of its #include line,
// between #line directives naming the include's lines, as k.glsl for the GL driver; the
// pasted files' names in k.sourceNames.
void pasteForGl(std::string source, const std::string& includeText, const std::string& includeName,
                const std::string& shown, const IncludeOrigin* origin, backends::KernelSource& k);

}  // namespace brdfgen::conformance
