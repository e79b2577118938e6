// Scene parser: TOML text in, a scene or one UserError out (gen/scene.h), never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "gen/scene.h"
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const brdfgen::Scene scene = brdfgen::parseScene(text, "fuzz.toml");
    (void)brdfgen::describe(scene);
    if (scene.totalLights() < 1 || scene.totalLights() > 64) __builtin_trap();  // parseScene's promise
  } catch (const brdfgen::UserError&) {}
  return 0;
}
