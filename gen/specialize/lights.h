// The specializer's light rules (docs/scenes.md): brdf_shade and the light templates the
// scene needs. Unspecialized: every light type over one type-sorted brdf_Light array and three
// counts. Specialized: no code for a light type the scene lacks, one array per type sized by
// the scene's counts, and every fixed light folded in as literals.
#pragma once
#include <string>
#include <vector>

#include "gen/scene.h"
#include "gen/specialize.h"
#include "model/syntax.h"

namespace brdfgen::specializer {

// The include's tail: the light templates and brdf_shade, in target text.
struct Tail {
  std::string text;
  std::vector<std::string> templates;
  ShadeInterface shade;
};

// Appends what it leaves out to `removed` (specialize only).
Tail buildShade(const Scene& scene, const Syntax& syntax, bool specialize, std::vector<Removal>& removed);

}  // namespace brdfgen::specializer
