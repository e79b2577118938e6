// Emits the engine include for one variant: the term templates its key selects, then the
// brdf_direct assembly, spelled by a Syntax. Output is deterministic byte for byte.
#pragma once
#include <string>
#include <vector>

#include "gen/syntax.h"
#include "gen/variant_key.h"

namespace brdfgen {

struct EmitOptions {
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  std::string presetName;  // named in the header comment when the key came from a preset
};

struct Emitted {
  std::string text;                      // the include
  std::vector<std::string> templates;    // template files used, in emission order
};

// The key must be valid (requireValid).
Emitted emitInclude(const VariantKey& key, const EmitOptions& options);

// Rewrites neutral template text for a target: identifiers through the Syntax, term
// function names to their brdf_ names, float literals to the target precision. Comments
// and preprocessor lines pass through unchanged.
// With typesOnly, only real/realN and literals are rewritten (for the Syntax's own
// helpers, which call the target's builtins by their real names).
std::string spell(std::string_view text, const Syntax& syntax, bool typesOnly = false);

// A double as a float literal of the target ("0.045", "1e-07", "2.0").
std::string floatLiteral(double value, const Syntax& syntax);

}  // namespace brdfgen
