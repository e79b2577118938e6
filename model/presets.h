// Named variants: the BRDF an engine (or the lecture) actually ships.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen {

struct Preset {
  std::string_view name;
  std::string_view key;  // canonical variant key
  std::string_view description;
  std::string_view source;  // the public document it reproduces
  // The precision the engine ships it in, when it has one (filament-mobile: fp16). A hint
  // for front ends; every preset is still emitted and checked in every precision.
  std::optional<Precision> preferredPrecision = std::nullopt;
};

const std::vector<Preset>& presets();
// Throws UserError listing the presets when the name is unknown.
const Preset& findPreset(std::string_view name);
VariantKey presetKey(std::string_view name);

}  // namespace brdfgen
