// The template section expander (gen/sections.h): any template text expands or is one
// UserError, never a crash or a hang. Section names are on when their length is even;
// values are the name reversed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gen/sections.h"
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const std::string out = brdfgen::expandSections(
        text, [](std::string_view name) { return name.size() % 2 == 0; },
        [](std::string_view name) { return std::string(name.rbegin(), name.rend()); },
        [](std::string_view expanded, std::string_view) { return std::string(expanded); });
    if (out.size() > 2 * size + 16) __builtin_trap();  // values are no longer than their tags
  } catch (const brdfgen::UserError&) {}
  return 0;
}
