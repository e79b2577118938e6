// Everything that differs between the shading languages and precisions lives here,
// in the spirit of MaterialX's Syntax classes: templates are written once, in a neutral
// vocabulary (real, real3, saturate, mix, rsqrt, PI, plain float literals: the table
// model/vocabulary.def), and the Syntax spells each word for the target.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace brdfgen {

enum class Precision { fp32, fp16 };

// glsl_es: GLSL ES 3.10 (`#version 310 es`), spelled with GLSL's words (vocabulary.def's GLSL
// columns), fp32 only: ES has no 16-bit type, only the mediump hint.
enum class Language { glsl, hlsl, wgsl, glsl_es };
inline constexpr Language kLanguages[] = {Language::glsl, Language::hlsl, Language::wgsl, Language::glsl_es};
// GLSL and GLSL ES: the same words, front end and kernel ABI.
constexpr bool isGlsl(Language l) { return l == Language::glsl || l == Language::glsl_es; }
// Whether a language has the precision: GLSL ES has no 16-bit arithmetic type.
constexpr bool hasPrecision(Language l, Precision p) { return !(l == Language::glsl_es && p == Precision::fp16); }

std::string_view name(Language);
std::string_view name(Precision);
Language parseLanguage(std::string_view);    // throws UserError listing glsl, hlsl, wgsl, glsl-es
Precision parsePrecision(std::string_view);  // throws UserError listing fp32, fp16

class Syntax {
 public:
  Syntax(Language lang, Precision prec) : lang_(lang), prec_(prec) {}
  Language language() const { return lang_; }
  Precision precision() const { return prec_; }

  // The target spelling of a template word, or the word itself when it needs none.
  std::string identifier(std::string_view word) const;
  // A floating-point literal written as in the template ("1.0", "1e-7") in the target's
  // precision: "1.0hf" for GLSL fp16, "1.0h" for HLSL and WGSL fp16.
  std::string floatLiteral(std::string_view literal) const;
  // A global constant declaration: "const float brdf_PI = 3.14...;" / "static const ..." /
  // WGSL's module-scope "const brdf_PI: f32 = 3.14...;".
  std::string constant(std::string_view type, std::string_view name, std::string_view value) const;
  // Lines the include needs before anything else (extensions; WGSL fp16's `enable f16;`).
  std::string prelude() const;
  // Whether the language has a preprocessor (#ifndef guards, #define, #include): WGSL has none,
  // so its includes are concatenated, not #included, and carry no guard.
  bool hasPreprocessor() const { return lang_ != Language::wgsl; }

  // The helper functions the target calls to spell the vocabulary (GLSL's brdf_saturate; HLSL
  // fp16's 16-bit intrinsics): the spellings `brdf_...` of vocabulary.def's functions, in its
  // row order, which is dependency order (a helper only calls helpers listed before it). Their
  // text is a template, templates/helpers/<language>/<name>.tmpl (read by the emitter); the
  // emitter emits a helper only when the include calls it.
  std::vector<std::string_view> helpers() const;

 private:
  Language lang_;
  Precision prec_;
};

}  // namespace brdfgen
