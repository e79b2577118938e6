// Emits the engine include for one variant: the term templates its key selects, then the
// brdf_direct assembly, spelled by a Syntax. Output is deterministic byte for byte.
#pragma once
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/syntax.h"
#include "model/terms.h"
#include "model/variant_key.h"

namespace brdfgen {

// What a scene lets the include leave out or fold (gen/specialize.h builds it). Without one
// the include is the variant's own, byte for byte.
struct Specialization {
  std::string command;                   // replaces "--preset NAME" / "--variant KEY" in the header
  std::vector<std::string> notes;        // header comment lines (without "// ") after the variant line
  std::vector<std::string> entryPoints;  // header comment lines replacing the "Entry point:" line
  // Per slot: neutral text replacing the row's expression, or dropped (not computed: its
  // {{#slot}} sections of brdf_direct.tmpl are left out, its {{^slot}} sections kept).
  std::array<std::optional<std::string>, kSlotCount> expressions;
  std::array<bool, kSlotCount> dropped{};
  std::map<std::string, std::string> templates;  // template path -> neutral text used instead
  std::string tail;                              // target text (already spelled) after brdf_direct
  std::vector<std::string> tailTemplates;        // the template files the tail was made from
};

struct EmitOptions {
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  std::string presetName;  // named in the header comment when the key came from a preset
  std::optional<Specialization> specialization = std::nullopt;
};

struct Emitted {
  std::string text;                    // the include
  std::vector<std::string> templates;  // template files used, in emission order
};

// The key must be valid (requireValid).
Emitted emitInclude(const VariantKey& key, const EmitOptions& options);

// Rewrites neutral template text for a target: identifiers through the Syntax, term
// function names to their brdf_ names, float literals to the target precision. Comments
// and preprocessor lines pass through unchanged.
// With typesOnly, only real/realN and literals are rewritten (for the Syntax's own
// helpers, which call the target's builtins by their real names).
std::string spell(std::string_view text, const Syntax& syntax, bool typesOnly = false);

// The text of one of Syntax::helpers(), in neutral vocabulary: the template
// templates/helpers/<language>/<helper>.tmpl (vocabulary.def says which words are helpers).
std::string_view helperText(Language lang, std::string_view helper);

// A double as a float literal of the target ("0.045", "1e-07", "2.0").
std::string floatLiteral(double value, const Syntax& syntax);
// The same in the neutral vocabulary of templates ("0.045", "2.0").
std::string floatLiteralNeutral(double value);

}  // namespace brdfgen
