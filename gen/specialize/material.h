// The specializer's material rules (docs/scenes.md): what a scene's fixed metalness, roughness
// range, f0 and diffuse flag let brdf_direct leave out or fold in. Each rule records the part it
// changed with the scene fact (field and line) that allowed it.
#pragma once
#include <string>
#include <vector>

#include "gen/emitter.h"
#include "gen/scene.h"
#include "gen/specialize.h"
#include "model/format.h"
#include "model/terms.h"

namespace brdfgen::specializer {

// Folds the scene's material facts into `spec` (dropped slots, rewritten templates and slot
// expressions) for a key resolved for format F; appends what it did to `removed` and the
// inputs brdf_direct then ignores to `ignored`.
//   metalness = 0: the factor (1.0 - metalness) of the split template goes (x * 1 = x);
//             = 1: the diffuse lobe goes (split/*.tmpl scale it by 1 - metalness = 0);
//   diffuse = false: the diffuse lobe goes (diffuse * albedo = 0);
//   fixed roughness, metalness, f0: literals, and every scalar slot computed from them alone
//   is folded to a literal; a clamp goes where the interval model proves it never acts over
//   the scene's roughness range.
template <ref::Format F>
void foldMaterial(const Scene& scene, const VariantKey& key, const TermPlan& plan, Specialization& spec,
                  std::vector<Removal>& removed, std::vector<std::string>& ignored);

}  // namespace brdfgen::specializer
