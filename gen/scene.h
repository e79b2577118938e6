// A scene file (TOML, docs/scenes.md): the lights a scene has and the facts its materials
// obey, so that `brdfgen emit --scene` can leave out what the scene never uses
// (gen/specialize.h). Parsing validates everything: a scene that loads is consistent.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen {

enum class LightType { directional, point, spot };
constexpr size_t kLightTypeCount = 3;
std::string_view name(LightType);

// A closed range of a material input; min == max is a constant.
struct Range {
  double min = 0, max = 1;
  bool constant() const { return min == max; }
};

// What the scene's materials obey. Each fact names the scene line it came from (0: the
// default, not written in the file).
struct MaterialFacts {
  std::optional<double> metalness;  // fixed value, or nullopt: varies over [0, 1]
  int metalnessLine = 0;
  Range roughness;  // perceptual roughness; default [0, 1]
  int roughnessLine = 0;
  bool roughnessGiven = false;
  std::optional<std::array<double, 3>> f0;  // fixed, or nullopt: varies over [0, 1]^3
  int f0Line = 0;
  bool diffuse = true;  // false: every albedo is black (no diffuse lobe)
  int diffuseLine = 0;
};

// One [[lights]] table: `count` lights of one type, either with every parameter fixed by
// the scene (count 1) or passed at run time through brdf_Light.
struct SceneLight {
  LightType type = LightType::directional;
  int line = 0;  // of the table's `type` key
  int count = 1;
  bool fixed = false;  // every parameter given: folded into the include as literals
  // Fixed parameters, as the 32-bit floats the engine would store (see brdf_Light).
  std::array<double, 3> direction{0, 0, -1};  // unit (normalized on load): directional, spot
  std::array<double, 3> position{0, 0, 0};    // point, spot
  std::array<double, 3> color{1, 1, 1};
  double intensity = 1;
  double range = 1;                   // point, spot
  double cosInner = 1, cosOuter = 0;  // spot
};

struct Scene {
  std::string path;        // as given
  std::string presetName;  // empty when the scene names a variant key
  VariantKey key;          // valid, not yet resolved for a precision
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  int variantLine = 0, langLine = 0, precisionLine = 0;
  MaterialFacts material;
  std::vector<SceneLight> lights;  // in file order

  int count(LightType t) const;         // lights of that type (all tables)
  int runtimeCount(LightType t) const;  // of them, passed at run time
  int totalLights() const;
};

// One light of the scene in canonical order: by type (directional, point, spot), fixed
// lights before run-time ones, file order within each. brdf_shade sums in this order, the
// unspecialized include takes its light array in this order, and so does the test record.
struct LightInstance {
  LightType type;
  const SceneLight* source;
  int instance;  // 0 .. source->count - 1
};
std::vector<LightInstance> orderedLights(const Scene& scene);

// Throws UserError "FILE:LINE: FIELD: what is wrong" for an unreadable file, a TOML syntax
// error, an unknown key, a wrong type or a contradiction.
Scene loadScene(const std::string& path);
Scene parseScene(std::string_view text, const std::string& path);

// "3 point lights (run time), 1 spot light (fixed); metalness 0, roughness in [0.2, 1], ..."
std::string describe(const Scene& scene);

}  // namespace brdfgen
