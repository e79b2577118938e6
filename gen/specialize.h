// Specializing the include to a scene (docs/scenes.md): brdf_direct plus a brdf_shade entry
// point over the scene's lights, with everything the scene never uses left out and every
// fact it fixes folded in. Each part left out is recorded with the scene fact that allowed
// it, for the include's header comment and for `emit --manifest`.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "gen/emitter.h"
#include "gen/scene.h"

namespace brdfgen {

// Rules (never where they would change a result on the scene's domain):
//   lights     no code for a light type the scene lacks; one array per type sized by the
//              scene's counts instead of a type-sorted array + counts; fixed lights folded
//              in as literals (no brdf_Light at all when every light is fixed)
//   metalness  = 0: the factor (1.0 - metalness) of the split term goes (x * 1 = x);
//              = 1: the diffuse lobe goes (split/*.tmpl scale it by 1 - metalness = 0);
//              any other fixed value: a literal
//   diffuse    off (black albedo): the diffuse lobe goes (diffuse * albedo = 0)
//   roughness  constant: a literal, and every slot computed from it alone becomes a literal;
//              a clamp (max/min/clamp/saturate in a slot expression) goes where the interval
//              model (model/interval.h, in check's warn tier: warnLooseness) proves it
//              inactive for every roughness of the scene's range in the target precision
//   f0         fixed: a literal

struct Removal {
  std::string part;    // what the include leaves out or folds
  std::string reason;  // the scene fact that allowed it
  std::string field;   // the scene field it rests on ("material.metalness", "lights[0]")
  int line = 0;        // of that field in the scene file (0: not written, a default)
  // true: the specialized include computes bit for bit what the unspecialized one does on
  // the scene's domain; false: constants are folded (by the generator or the compiler), so
  // the results agree within the interval tolerance model.
  bool exact = true;
};

// How brdf_shade takes its lights.
struct ShadeInterface {
  // true: brdf_Light lights[BRDF_MAX_LIGHTS], uint directionalCount, uint pointCount,
  // uint spotCount (every light, sorted by type: orderedLights()).
  bool generic = true;
  // Otherwise one brdf_Light array per type for the run-time lights, of these sizes (0: no
  // parameter), named directionalLights, pointLights, spotLights.
  std::array<int, kLightTypeCount> arrays{};
  std::string signature;  // the declaration, in neutral vocabulary
};

struct SceneInclude {
  Emitted emitted;
  bool specialized = false;
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  VariantKey key;                // resolved for the precision
  std::vector<Removal> removed;  // empty when not specialized
  ShadeInterface shade;
  bool exact() const;  // every removal exact
};

// The include for a scene in one language and precision; specialize = false gives the
// unspecialized scene include (the variant's brdf_direct and a brdf_shade for every light
// type taking every light at run time), the baseline a specialized include is proved against.
SceneInclude emitScene(const Scene& scene, Language lang, Precision precision, bool specialize);

// The manifest: what was left out and why, as JSON (`emit --manifest`).
std::string manifestJson(const Scene& scene, const SceneInclude& include, const std::string& output);

}  // namespace brdfgen
