#include "gen/specialize.h"

// Specializing the include to a scene: the passes in gen/specialize/ (expr: slot expressions
// as trees; evaluator: folding over the scene's domain; material: the material rules; lights:
// brdf_shade and the light rules; manifest: emit --manifest), run here in order.
#include "gen/specialize/lights.h"
#include "gen/specialize/material.h"
#include "model/error.h"

namespace brdfgen {

bool SceneInclude::exact() const {
  for (const auto& r : removed)
    if (!r.exact) return false;
  return true;
}

SceneInclude emitScene(const Scene& scene, Language lang, Precision precision, bool specialize) {
  // brdf_shade's light templates take out-parameters and a #define'd light count: GLSL and HLSL.
  if (lang == Language::wgsl || lang == Language::glsl_es)
    throw UserError("scenes (brdf_shade) are emitted in GLSL and HLSL only, not yet in " + std::string(name(lang)) +
                    ": use --lang glsl or hlsl");
  SceneInclude inc;
  inc.lang = lang;
  inc.precision = precision;
  inc.specialized = specialize;
  inc.key = resolvedFor(scene.key, precision);
  const Syntax syntax(lang, precision);
  const TermPlan plan = planFor(inc.key);

  Specialization spec;
  spec.command = "--scene " + scene.path + (specialize ? "" : " --no-specialize");
  std::vector<std::string> ignored;
  if (specialize) {
    if (precision == Precision::fp16)
      specializer::foldMaterial<ref::Format::fp16>(scene, inc.key, plan, spec, inc.removed, ignored);
    else
      specializer::foldMaterial<ref::Format::fp32>(scene, inc.key, plan, spec, inc.removed, ignored);
  }
  specializer::Tail tail = specializer::buildShade(scene, syntax, specialize, inc.removed);
  spec.tail = tail.text;
  spec.tailTemplates = tail.templates;
  inc.shade = tail.shade;

  spec.notes.push_back("scene: " + scene.path + ": " + describe(scene));
  if (!specialize) {
    spec.notes.push_back("not specialized: every light type, every light passed at run time (--no-specialize)");
  } else {
    spec.notes.push_back("specialized for the scene; left out or folded (emit --manifest lists the same):");
    for (const Removal& r : inc.removed) spec.notes.push_back("  - " + r.part + ": " + r.reason);
    if (!ignored.empty()) {
      std::string list;
      for (const auto& i : ignored) list += (list.empty() ? "" : ", ") + i;
      spec.notes.push_back("brdf_direct and brdf_shade ignore: " + list);
    }
  }
  std::string args;
  if (inc.shade.generic) {
    args = ", lights, directionalCount, pointCount, spotCount";
  } else {
    for (LightType t : {LightType::directional, LightType::point, LightType::spot})
      if (inc.shade.arrays[static_cast<size_t>(t)] > 0) args += ", " + std::string(name(t)) + "Lights";
  }
  const bool half = precision == Precision::fp16;
  spec.entryPoints = {
      "Entry points: brdf_shade(n, v, position, albedo, roughness, metalness, f0" + args +
          ") for the scene's lights (declared at the end, with the brdf_Light layout where it takes lights);",
      "  brdf_direct(n, v, l, albedo, roughness, metalness, f0) for one light of unit radiance. All " +
          std::string(half ? "16-bit" : "32-bit") + " floats" +
          (half ? " except position and brdf_Light (32-bit)." : "."),
  };
  EmitOptions options{lang, precision, scene.presetName, spec};
  inc.emitted = emitInclude(scene.key, options);
  return inc;
}

}  // namespace brdfgen
