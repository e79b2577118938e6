#include "gen/specialize/lights.h"

#include <array>
#include <cctype>
#include <cmath>
#include <map>

#include "gen/emitter.h"
#include "gen/sections.h"
#include "gen/specialize/expr.h"
#include "gen/template_store.h"
#include "model/error.h"
#include "model/precision.h"

namespace brdfgen::specializer {

using ref::Format;

namespace {

constexpr std::array<std::string_view, 5> kLightFunctions = {"Falloff_Distance", "Falloff_Spot", "Light_Directional",
                                                             "Light_Point", "Light_Spot"};

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Replaces whole words.
std::string replaceWord(std::string text, std::string_view word, std::string_view with) {
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at)) {
    const bool start = at == 0 || !isWordChar(text[at - 1]);
    const bool end = at + word.size() >= text.size() || !isWordChar(text[at + word.size()]);
    if (start && end) {
      text.replace(at, word.size(), with);
      at += with.size();
    } else {
      at += word.size();
    }
  }
  return text;
}

// Neutral text of the light templates and brdf_shade.tmpl to target text: the light
// functions get their brdf_ names, the 32-bit types (f32x3, f32x4: brdf_Light and position
// stay 32-bit in every precision) their spelling, then the Syntax spells the rest, and the
// 32-bit literals (brdf_RAW_<i>_ markers) go in last so no precision suffix reaches them.
class TailWriter {
 public:
  explicit TailWriter(const Syntax& syntax) : syntax_(syntax) {}
  std::string raw(std::string text) {
    raws_.push_back(std::move(text));
    return "brdf_RAW_" + std::to_string(raws_.size() - 1) + "_";
  }
  std::string f32(std::string_view type) const {
    const bool glsl = syntax_.language() == Language::glsl;
    if (type == "f32x3") return glsl ? "vec3" : "float3";
    if (type == "f32x4") return glsl ? "vec4" : "float4";
    return "float";
  }
  std::string finish(std::string text) const {
    for (std::string_view f : kLightFunctions) text = replaceWord(text, f, "brdf_" + std::string(f));
    for (std::string_view t : {"f32x3", "f32x4"}) text = replaceWord(text, t, f32(t));
    text = spell(text, syntax_);
    for (size_t i = raws_.size(); i-- > 0;) text = replaceWord(text, "brdf_RAW_" + std::to_string(i) + "_", raws_[i]);
    return text;
  }

 private:
  const Syntax& syntax_;
  std::vector<std::string> raws_;
};

// brdf_shade.tmpl's sections are named flags and values (gen/sections.h); values may span lines.
std::string expandShade(std::string_view text, const std::map<std::string, bool>& flags,
                        const std::map<std::string, std::string>& values) {
  return expandSections(
      text, [&](std::string_view n) { return flags.at(std::string(n)); },
      [&](std::string_view n) { return values.at(std::string(n)); },
      [](std::string_view expanded, std::string_view line) {
        // A placeholder alone on its line that expands to nothing leaves no blank line.
        return expanded == "\n" && line != "\n" ? std::string() : std::string(expanded);
      });
}

std::string lightLabel(const Scene& scene, const SceneLight& l) {
  const size_t index = static_cast<size_t>(&l - scene.lights.data());
  return "lights[" + std::to_string(index) + "]";
}

}  // namespace

Tail buildShade(const Scene& scene, const Syntax& syntax, bool specialize, std::vector<Removal>& removed) {
  const Format F = ref::formatOf(syntax.precision());
  TailWriter w(syntax);
  Tail tail;
  tail.shade.generic = !specialize;
  std::array<bool, kLightTypeCount> has{};
  for (LightType t : {LightType::directional, LightType::point, LightType::spot})
    has[static_cast<size_t>(t)] = !specialize || scene.count(t) > 0;
  const bool dir = has[0], pointOrSpot = has[1] || has[2], spot = has[2];
  const int firstLine = scene.lights.empty() ? 0 : scene.lights.front().line;

  std::vector<std::string_view> functions;
  if (pointOrSpot) functions.push_back("Falloff_Distance");
  if (spot) functions.push_back("Falloff_Spot");
  if (dir) functions.push_back("Light_Directional");
  if (pointOrSpot) functions.push_back("Light_Point");
  if (spot) functions.push_back("Light_Spot");
  std::string text;
  for (std::string_view f : functions) {
    const std::string path = "lights/" + std::string(f) + ".tmpl";
    text += "\n" + std::string(templateText(path));
    tail.templates.push_back(path);
  }
  if (specialize) {
    if (!dir)
      removed.push_back({"directional lights: lights/Light_Directional.tmpl", "the scene has no directional lights",
                         "lights", firstLine, true});
    if (!pointOrSpot)
      removed.push_back({"point lights: lights/Light_Point.tmpl, lights/Falloff_Distance.tmpl",
                         "the scene has no point or spot lights", "lights", firstLine, true});
    if (!spot)
      removed.push_back({"spot lights: lights/Light_Spot.tmpl, lights/Falloff_Spot.tmpl",
                         "the scene has no spot lights", "lights", firstLine, true});
  }

  // How each type reads a brdf_Light `L`, and how a fixed light spells the same numbers.
  auto call = [&](LightType t, const std::string& L) {
    const std::string toLight = "real3(" + L + ".positionOrDirection_type.xyz - position)";
    const std::string color = "real3(" + L + ".color_intensity.xyz)", intensity = "real(" + L + ".color_intensity.w)";
    switch (t) {
      case LightType::directional:
        return "Light_Directional(real3(" + L + ".positionOrDirection_type.xyz), " + color + ", " + intensity + ", l)";
      case LightType::point:
        return "Light_Point(" + toLight + ", " + color + ", " + intensity + ", real(" + L + ".direction_range.w), l)";
      case LightType::spot:
        return "Light_Spot(" + toLight + ", real3(" + L + ".direction_range.xyz), " + color + ", " + intensity +
               ", real(" + L + ".direction_range.w), real(" + L + ".cone.x), real(" + L + ".cone.y), l)";
    }
    return std::string();
  };
  // A fixed light's number becomes a literal of the include's format. One that format cannot
  // hold (above 65504 in fp16) would be an inf literal, which no compiler takes. A nonzero one
  // below its smallest normal number (range = 1e-45 in fp32) is a subnormal literal, which a
  // compiler or device may flush to 0 or not: the specialized include then computes another
  // scene than the unspecialized one (180 of 200 vectors failed, 2.6e70 relative error), and
  // not even the same one from run to run. Both are refused at the scene's line.
  auto lit = [&](double v, const SceneLight& l, const char* field) {
    const double in = inputValue(v, F);
    const std::string where =
        scene.path + ":" + std::to_string(l.line) + ": " + lightLabel(scene, l) + "." + field + ": " + formatNumber(v);
    const std::string format(name(syntax.precision()));
    if (!std::isfinite(in))
      throw UserError(where + " is above the " + format + " maximum " + formatNumber(ref::traits(F).maxFinite) +
                      " the include computes in; scale the scene's units down or emit it for fp32");
    if (in != 0 && std::fabs(in) < ref::traits(F).minNormal())
      throw UserError(where + " is below the smallest normal " + format + " number " +
                      formatNumber(ref::traits(F).minNormal()) +
                      ", which a device may flush to 0; give 0 or a normal number, or pass the light at run time");
    return literal(in, F);
  };
  auto lit3 = [&](const std::array<double, 3>& v, const SceneLight& l, const char* field) {
    return "real3(" + lit(v[0], l, field) + ", " + lit(v[1], l, field) + ", " + lit(v[2], l, field) + ")";
  };
  auto fixedCall = [&](const SceneLight& l) {
    // The position stays 32-bit: a literal of the 32-bit type, spelled without a suffix.
    auto toLightOf = [&] {
      return "real3(" +
             w.raw(w.f32("f32x3") + "(" + literal(l.position[0], Format::fp32) + ", " +
                   literal(l.position[1], Format::fp32) + ", " + literal(l.position[2], Format::fp32) + ")") +
             " - position)";
    };
    switch (l.type) {
      case LightType::directional:
        return "Light_Directional(" + lit3(l.direction, l, "direction") + ", " + lit3(l.color, l, "color") + ", " +
               lit(l.intensity, l, "intensity") + ", l)";
      case LightType::point:
        return "Light_Point(" + toLightOf() + ", " + lit3(l.color, l, "color") + ", " +
               lit(l.intensity, l, "intensity") + ", " + lit(l.range, l, "range") + ", l)";
      case LightType::spot:
        return "Light_Spot(" + toLightOf() + ", " + lit3(l.direction, l, "direction") + ", " +
               lit3(l.color, l, "color") + ", " + lit(l.intensity, l, "intensity") + ", " + lit(l.range, l, "range") +
               ", " + lit(l.cosInner, l, "cos_inner") + ", " + lit(l.cosOuter, l, "cos_outer") + ", l)";
    }
    return std::string();
  };
  const std::string accumulate = "sum += brdf_direct(n, v, l, albedo, roughness, metalness, f0) * radiance;\n";

  std::string params, doc, body;
  const char* loopVar[] = {"i", "j", "k"};
  if (!specialize) {
    params = ", brdf_Light lights[BRDF_MAX_LIGHTS], uint directionalCount, uint pointCount, uint spotCount";
    doc =
        "// Lights: lights[0 .. directionalCount - 1] are directional, the next pointCount point lights, the\n"
        "// next spotCount spot lights (sorted by type), with directionalCount + pointCount + spotCount <=\n"
        "// BRDF_MAX_LIGHTS.\n";
    const std::string offset[] = {"", "directionalCount + ", "directionalCount + pointCount + "};
    const char* countName[] = {"directionalCount", "pointCount", "spotCount"};
    for (LightType t : {LightType::directional, LightType::point, LightType::spot}) {
      const size_t ti = static_cast<size_t>(t);
      const std::string var = loopVar[ti], L = std::string(name(t)) + "Light";
      body += "    for (uint " + var + " = 0u; " + var + " < " + countName[ti] + "; ++" + var + ")\n    {\n";
      body += "        brdf_Light " + L + " = lights[" + offset[ti] + var + "];\n";
      body += "        radiance = " + call(t, L) + ";\n        " + accumulate + "    }\n";
    }
  } else {
    std::string arrays;
    for (LightType t : {LightType::directional, LightType::point, LightType::spot}) {
      const size_t ti = static_cast<size_t>(t);
      // Fixed lights first, then the run-time ones (orderedLights()).
      for (const SceneLight& l : scene.lights) {
        if (l.type != t || !l.fixed) continue;
        body += "    // " + lightLabel(scene, l) + " (scene line " + std::to_string(l.line) +
                "): " + std::string(name(t)) + " light, fixed\n";
        body += "    radiance = " + fixedCall(l) + ";\n    " + accumulate;
      }
      const int runtime = scene.runtimeCount(t);
      tail.shade.arrays[ti] = runtime;
      if (runtime == 0) continue;
      const std::string array = std::string(name(t)) + "Lights", var = loopVar[ti];
      const std::string L = std::string(name(t)) + "Light";
      params += ", brdf_Light " + array + "[" + std::to_string(runtime) + "]";
      arrays += (arrays.empty() ? "" : ", ") + std::to_string(runtime) + " " + std::string(name(t));
      std::string from;
      for (const SceneLight& l : scene.lights)
        if (l.type == t && !l.fixed)
          from += (from.empty() ? "" : ", ") + lightLabel(scene, l) + " at line " + std::to_string(l.line);
      doc += "// " + array + ": the scene's " + std::to_string(runtime) + " " + std::string(name(t)) + " light" +
             (runtime == 1 ? "" : "s") + " passed at run time: " + from + ".\n";
      body += "    // " + array + ": " + from + "\n";
      body += "    for (uint " + var + " = 0u; " + var + " < " + std::to_string(runtime) + "u; ++" + var + ")\n    {\n";
      body += "        brdf_Light " + L + " = " + array + "[" + var + "];\n";
      body += "        radiance = " + call(t, L) + ";\n        " + accumulate + "    }\n";
    }
    const bool anyRuntime = !params.empty();
    if (!anyRuntime) {
      doc = "// Lights: every light of the scene is fixed and folded in below; brdf_shade takes none.\n";
      removed.push_back({"the brdf_Light struct and brdf_shade's light parameters",
                         "every light of the scene gives all its parameters", "lights", firstLine, true});
    } else {
      removed.push_back(
          {"the type-sorted light array, its three counts and BRDF_MAX_LIGHTS: brdf_shade takes one "
           "array per type (" +
               arrays + ")",
           "the scene fixes how many lights of each type it has", "lights", firstLine, true});
    }
    for (const SceneLight& l : scene.lights)
      if (l.fixed)
        removed.push_back({"run-time parameters of " + lightLabel(scene, l) + " (a " + std::string(name(l.type)) +
                               " light): folded in as literals",
                           lightLabel(scene, l) + " gives every parameter", lightLabel(scene, l), l.line, false});
  }
  if (!doc.empty() && doc.back() == '\n') doc.pop_back();
  if (!body.empty() && body.back() == '\n') body.pop_back();
  const bool structNeeded = !specialize || !params.empty();
  std::string shadeText =
      expandShade(templateText("brdf_shade.tmpl"), {{"struct", structNeeded}, {"generic", !specialize}},
                  {{"doc", doc}, {"params", params}, {"lights", body}});
  tail.templates.push_back("brdf_shade.tmpl");
  text += shadeText;
  tail.text = w.finish(text);
  tail.shade.signature = w.finish(
      "real3 brdf_shade(real3 n, real3 v, f32x3 position, real3 albedo, real roughness, real metalness, real3 f0" +
      params + ")");
  return tail;
}

}  // namespace brdfgen::specializer
