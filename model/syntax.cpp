#include "model/syntax.h"

#include <array>
#include <utility>

#include "model/error.h"

namespace brdfgen {

std::string_view name(Language l) { return l == Language::glsl ? "glsl" : "hlsl"; }
std::string_view name(Precision p) { return p == Precision::fp32 ? "fp32" : "fp16"; }

Language parseLanguage(std::string_view s) {
  if (s == "glsl") return Language::glsl;
  if (s == "hlsl") return Language::hlsl;
  throw UserError("unknown language '" + std::string(s) + "'; use one of: glsl, hlsl");
}

Precision parsePrecision(std::string_view s) {
  if (s == "fp32") return Precision::fp32;
  if (s == "fp16") return Precision::fp16;
  throw UserError("unknown precision '" + std::string(s) + "'; use one of: fp32, fp16");
}

namespace {

struct Spelling {
  std::string_view word;
  std::array<std::string_view, 4> target;  // glsl fp32, glsl fp16, hlsl fp32, hlsl fp16
};

// The whole vocabulary difference between the four targets.
constexpr Spelling kSpellings[] = {
    // glslang's HLSL front end has no 16-bit overloads of the intrinsics (it converts half
    // arguments to float and returns float), so HLSL fp16 calls brdf_ helpers instead:
    // exact ones written in 16-bit arithmetic, transcendental ones evaluated in fp32 and
    // rounded back (see helpers()).
    {"max", {"max", "max", "max", "brdf_max"}},
    {"min", {"min", "min", "min", "brdf_min"}},
    {"clamp", {"clamp", "clamp", "clamp", "brdf_clamp"}},
    {"abs", {"abs", "abs", "abs", "brdf_abs"}},
    {"dot", {"dot", "dot", "dot", "brdf_dot"}},
    {"cross", {"cross", "cross", "cross", "brdf_cross"}},
    {"length", {"length", "length", "length", "brdf_length"}},
    {"normalize", {"normalize", "normalize", "normalize", "brdf_normalize"}},
    {"pow", {"pow", "pow", "pow", "brdf_pow"}},
    {"sqrt", {"sqrt", "sqrt", "sqrt", "brdf_sqrt"}},
    {"exp", {"exp", "exp", "exp", "brdf_exp"}},
    {"exp2", {"exp2", "exp2", "exp2", "brdf_exp2"}},
    {"log", {"log", "log", "log", "brdf_log"}},
    {"log2", {"log2", "log2", "log2", "brdf_log2"}},
    // HLSL spells 16-bit floats `half` (16-bit for real with -enable-16bit-types, which
    // brdfgen always passes); glslang 12's HLSL front end has no float16_t.
    {"real", {"float", "float16_t", "float", "half"}},
    {"real2", {"vec2", "f16vec2", "float2", "half2"}},
    {"real3", {"vec3", "f16vec3", "float3", "half3"}},
    {"real4", {"vec4", "f16vec4", "float4", "half4"}},
    {"saturate", {"brdf_saturate", "brdf_saturate", "saturate", "brdf_saturate"}},
    {"mix", {"mix", "mix", "lerp", "brdf_lerp"}},
    {"rsqrt", {"inversesqrt", "inversesqrt", "rsqrt", "brdf_rsqrt"}},
    {"PI", {"brdf_PI", "brdf_PI", "brdf_PI", "brdf_PI"}},
};

}  // namespace

std::string Syntax::identifier(std::string_view word) const {
  const size_t column = (lang_ == Language::hlsl ? 2 : 0) + (prec_ == Precision::fp16 ? 1 : 0);
  for (const auto& s : kSpellings)
    if (s.word == word) return std::string(s.target[column]);
  return std::string(word);
}

std::string Syntax::floatLiteral(std::string_view literal) const {
  std::string out(literal);
  if (prec_ == Precision::fp16) out += lang_ == Language::glsl ? "hf" : "h";
  return out;
}

std::string Syntax::constant(std::string_view type, std::string_view nm,
                             std::string_view value) const {
  std::string out = lang_ == Language::glsl ? "const " : "static const ";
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
  return "";
}

std::vector<Syntax::Helper> Syntax::helpers() const {
  std::vector<Helper> out;
  if (lang_ == Language::glsl) {
    out.push_back({"brdf_saturate",
                   "// saturate(x) = clamp(x, 0, 1): HLSL's builtin, spelled out for GLSL.\n"
                   "real brdf_saturate(real x) { return clamp(x, 0.0, 1.0); }\n"
                   "real3 brdf_saturate(real3 x) { return clamp(x, 0.0, 1.0); }\n"});
    return out;
  }
  if (prec_ == Precision::fp32) return out;
  // HLSL fp16 (see kSpellings): exact functions in 16-bit arithmetic...
  auto exact = [&](const char* nm, const char* comment, const char* scalar, const char* vec) {
    out.push_back({nm, std::string("// ") + comment + "\n" + scalar + "\n" + vec + "\n"});
  };
  exact("brdf_max", "max, min, clamp, abs in 16-bit arithmetic (glslang's HLSL intrinsics would use fp32).",
        "real brdf_max(real a, real b) { return a > b ? a : b; }",
        "real3 brdf_max(real3 a, real3 b) { return real3(brdf_max(a.x, b.x), brdf_max(a.y, b.y), brdf_max(a.z, b.z)); }");
  exact("brdf_min", "min in 16-bit arithmetic.", "real brdf_min(real a, real b) { return a < b ? a : b; }",
        "real3 brdf_min(real3 a, real3 b) { return real3(brdf_min(a.x, b.x), brdf_min(a.y, b.y), brdf_min(a.z, b.z)); }");
  exact("brdf_clamp", "clamp in 16-bit arithmetic.",
        "real brdf_clamp(real x, real lo, real hi) { return brdf_min(brdf_max(x, lo), hi); }",
        "real3 brdf_clamp(real3 x, real lo, real hi) { return real3(brdf_clamp(x.x, lo, hi), brdf_clamp(x.y, lo, hi), brdf_clamp(x.z, lo, hi)); }");
  exact("brdf_saturate", "saturate in 16-bit arithmetic.",
        "real brdf_saturate(real x) { return brdf_clamp(x, 0.0, 1.0); }",
        "real3 brdf_saturate(real3 x) { return brdf_clamp(x, 0.0, 1.0); }");
  exact("brdf_abs", "abs in 16-bit arithmetic.", "real brdf_abs(real x) { return x < 0.0 ? -x : x; }",
        "real3 brdf_abs(real3 x) { return real3(brdf_abs(x.x), brdf_abs(x.y), brdf_abs(x.z)); }");
  exact("brdf_dot", "dot as multiply-add in 16-bit arithmetic.",
        "real brdf_dot(real3 a, real3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }", "");
  exact("brdf_cross", "cross in 16-bit arithmetic.",
        "real3 brdf_cross(real3 a, real3 b) { return real3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }",
        "");
  exact("brdf_lerp", "lerp as the SPIR-V spec defines mix: x (1 - a) + y a.",
        "real brdf_lerp(real x, real y, real a) { return x * (1.0 - a) + y * a; }",
        "real3 brdf_lerp(real3 x, real3 y, real a) { return x * (1.0 - a) + y * a; }");
  // ...transcendental ones in fp32, rounded back to 16 bits (at least as accurate as a
  // 16-bit unit, so the fp16 tolerance model still holds).
  for (const char* fn : {"pow", "sqrt", "rsqrt", "exp", "exp2", "log", "log2"}) {
    const std::string f = fn, b = "brdf_" + f;
    const bool binary = f == "pow";
    out.push_back({b, binary ? "// " + f + " in fp32, rounded to 16 bits: glslang's HLSL has no 16-bit " + f + ".\n" +
                                   "real " + b + "(real x, real y) { return (real)" + f + "((float)x, (float)y); }\n"
                             : "// " + f + " in fp32, rounded to 16 bits: glslang's HLSL has no 16-bit " + f + ".\n" +
                                   "real " + b + "(real x) { return (real)" + f + "((float)x); }\n"});
  }
  out.push_back({"brdf_length", "// length and normalize as the spec defines them: sqrt(dot(x, x)), x / length(x).\n"
                                "real brdf_length(real3 x) { return brdf_sqrt(brdf_dot(x, x)); }\n"});
  out.push_back({"brdf_normalize", "real3 brdf_normalize(real3 x) { return x / brdf_length(x); }\n"});
  return out;
}

}  // namespace brdfgen
