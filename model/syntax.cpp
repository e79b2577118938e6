#include "model/syntax.h"

#include "model/error.h"
#include "model/vocabulary.h"

namespace brdfgen {

std::string_view name(Language l) {
  switch (l) {
    case Language::glsl: return "glsl";
    case Language::hlsl: return "hlsl";
    case Language::wgsl: return "wgsl";
    case Language::glsl_es: return "glsl-es";
  }
  return "?";
}
std::string_view name(Precision p) { return p == Precision::fp32 ? "fp32" : "fp16"; }

Language parseLanguage(std::string_view s) {
  if (s == "glsl") return Language::glsl;
  if (s == "hlsl") return Language::hlsl;
  if (s == "wgsl") return Language::wgsl;
  if (s == "glsl-es") return Language::glsl_es;
  throw UserError("unknown language '" + std::string(s) + "'; use one of: glsl, hlsl, wgsl, glsl-es");
}

Precision parsePrecision(std::string_view s) {
  if (s == "fp32") return Precision::fp32;
  if (s == "fp16") return Precision::fp16;
  throw UserError("unknown precision '" + std::string(s) + "'; use one of: fp32, fp16");
}

namespace {
// The column of a target in vocabulary.def: glsl fp32, glsl fp16, hlsl fp32, hlsl fp16, wgsl fp32,
// wgsl fp16; GLSL ES reads GLSL's.
size_t column(Language lang, Precision prec) {
  const Language words = lang == Language::glsl_es ? Language::glsl : lang;
  return 2 * static_cast<size_t>(words) + (prec == Precision::fp16 ? 1 : 0);
}
}  // namespace

std::string Syntax::identifier(std::string_view word) const {
  const size_t c = column(lang_, prec_);
  for (const VocabularyWord& w : vocabulary())
    if (w.word == word) return std::string(w.spelling[c]);
  return std::string(word);
}

std::string Syntax::floatLiteral(std::string_view literal) const {
  std::string out(literal);
  if (prec_ == Precision::fp16) out += isGlsl(lang_) ? "hf" : "h";  // WGSL's f16 suffix is h
  return out;
}

std::string Syntax::constant(std::string_view type, std::string_view nm, std::string_view value) const {
  if (lang_ == Language::wgsl)
    return "const " + std::string(nm) + ": " + identifier(type) + " = " + std::string(value) + ';';
  std::string out = isGlsl(lang_) ? "const " : "static const ";
  out += identifier(type);
  out += ' ';
  out += nm;
  out += " = ";
  out += value;
  out += ';';
  return out;
}

std::string Syntax::prelude() const {
  if (lang_ == Language::glsl && prec_ == Precision::fp16)
    return "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n\n";
  if (lang_ == Language::wgsl && prec_ == Precision::fp16) return "enable f16;\n\n";
  return "";
}

std::vector<std::string_view> Syntax::helpers() const {
  // vocabulary.def's rows are in dependency order: a helper calls only helpers of rows above it.
  std::vector<std::string_view> out;
  const size_t c = column(lang_, prec_);
  for (const VocabularyWord& w : vocabulary())
    if (w.helperIn(c)) out.push_back(w.spelling[c]);
  return out;
}

}  // namespace brdfgen
