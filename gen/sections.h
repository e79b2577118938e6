// The mustache subset the assembly templates use (templates/brdf_direct.tmpl, brdf_shade.tmpl):
//   {{#name}} ... {{/name}}  keeps its lines when isOn(name)   (whole lines, nestable)
//   {{^name}} ... {{/name}}  keeps its lines when !isOn(name)
//   {{name}}                 anywhere in a kept line: valueOf(name)
// Each kept line, expanded, goes through finish(expanded, original) (both with their newline),
// whose result is emitted: the emitter spells it for the target, the scene tail drops a line
// that expanded to nothing.
#pragma once
#include <functional>
#include <string>
#include <string_view>

namespace brdfgen {

std::string expandSections(std::string_view text, const std::function<bool(std::string_view)>& isOn,
                           const std::function<std::string(std::string_view)>& valueOf,
                           const std::function<std::string(std::string_view, std::string_view)>& finish);

}  // namespace brdfgen
