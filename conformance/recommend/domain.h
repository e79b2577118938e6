// recommend's domain: the vectors a variant is measured on. For a scene, its lights give l and
// its material facts the inputs (roughness, metalness, f0, albedo as the specializer reads
// them, docs/scenes.md); the stiff categories are kept with their geometry and their material
// inputs moved into the scene's ranges. Without a scene, the contract's whole domain.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "conformance/vectors/vectors.h"
#include "gen/scene.h"
#include "model/format.h"

namespace brdfgen::recommend {

struct Domain {
  std::string description;
  std::vector<vectors::BrdfInput> records;  // rounded to the format, every one in the contract's domain
  std::vector<uint8_t> category;            // index into vectors::categories() of each record
  std::vector<size_t> categories;           // the rows, in order
};

// `randomCount` vectors drawn from the scene's lights and material (category `random`), and
// the stiff categories restricted to the scene's material: those of `stiff` (indices into
// vectors::categories()), or every one when it is not given.
using StiffCategories = std::optional<std::vector<size_t>>;
Domain sceneDomain(const Scene& scene, Precision precision, uint64_t randomCount, uint64_t seed,
                   const StiffCategories& stiff = std::nullopt);
// Every in-contract category, `randomCount` random vectors.
Domain contractDomain(Precision precision, uint64_t randomCount, uint64_t seed,
                      const StiffCategories& stiff = std::nullopt);
// The records the budget holds a variant to (budget.h's budgeted()): what the search scores on.
Domain draws(const Domain& domain);
// About `count` records spread evenly over the domain (every category keeps some).
Domain subsetOf(const Domain& domain, size_t count);

}  // namespace brdfgen::recommend
