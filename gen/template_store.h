// The shader templates, embedded into the binary at build time (gen/embed_templates.cmake)
// so the CLI works from any directory. Names are paths under templates/, e.g. "ndf/D_GGX.tmpl".
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace brdfgen {

// Throws std::logic_error for a name that was not embedded (a build bug, not user error).
std::string_view templateText(std::string_view name);
std::vector<std::string_view> templateNames();

}  // namespace brdfgen
