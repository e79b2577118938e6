// Variant-key parser: any text is a key (valid or not) or one UserError, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "model/error.h"
#include "model/variant_key.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const brdfgen::VariantKey key = brdfgen::VariantKey::parse(text);
    const std::string spelled = key.str();
    brdfgen::requireValid(key);
    // A key that parsed spells itself back to a key that parses to the same spelling.
    if (brdfgen::VariantKey::parse(spelled).str() != spelled) __builtin_trap();
  } catch (const brdfgen::UserError&) {}
  return 0;
}
