// The template vocabulary (model/vocabulary.def) as data: each word's kind, signature, its
// spelling in the six targets and why a target spells it as it does. Syntax::identifier and
// Syntax::helpers read it; docs/architecture.md's table is checked against it. (The
// compile-time checks of the scalar types: model/vocabulary_check.h, model/vocabulary.cpp.)
#pragma once
#include <array>
#include <span>
#include <string_view>

namespace brdfgen {

enum class WordKind { type, constant, function, clamp };

struct VocabularyWord {
  WordKind kind;
  std::string_view word;
  std::string_view signature;                // "real(real, real)"; a constant's type; "NONE" for a type
  std::array<std::string_view, 6> spelling;  // glsl fp32, glsl fp16, hlsl fp32, hlsl fp16, wgsl fp32, wgsl fp16
  std::string_view reason;
  // A function spelled brdf_... in a target calls the helper of that name
  // (templates/helpers/<language>/<spelling>.tmpl).
  bool helperIn(size_t target) const {
    return (kind == WordKind::function || kind == WordKind::clamp) && spelling[target].starts_with("brdf_");
  }
};

// The rows of vocabulary.def, in order.
inline constexpr VocabularyWord kVocabulary[] = {
#define BRDF_WORD(kind, word, signature, glsl32, glsl16, hlsl32, hlsl16, wgsl32, wgsl16, reason) \
  {WordKind::kind, #word, #signature, {glsl32, glsl16, hlsl32, hlsl16, wgsl32, wgsl16}, reason},
#include "model/vocabulary.def"
#undef BRDF_WORD
};
inline std::span<const VocabularyWord> vocabulary() { return kVocabulary; }

inline std::string_view name(WordKind k) {
  switch (k) {
    case WordKind::type: return "type";
    case WordKind::constant: return "constant";
    case WordKind::function: return "function";
    case WordKind::clamp: return "clamp";
  }
  return "?";
}

}  // namespace brdfgen
