// The rows of model/terms.def as data, for the generator and for coverage checks.
#pragma once
#include <string_view>
#include <vector>

#include "model/variant_key.h"

namespace brdfgen {

// The locals of brdf_direct that axis values compute, in evaluation order.
enum class Slot { NdotL, NdotV, r, alpha, a2, D, f90, F, G, V, spec, Fd, diffuse };
constexpr size_t kSlotCount = 13;
std::string_view name(Slot);

struct TermRow {
  int id;  // line in terms.def
  Axis axis;
  std::string_view value;
  std::string_view templateName;  // "" for an inline expression
  Slot slot;
  std::string_view expression;  // shader text, neutral vocabulary
  bool computes = true;         // false for BRDF_VALUE rows: the value computes no local
  // BRDF_TERM_WHEN rows: the row applies only when whenAxis has whenValue, and then it
  // replaces the unconditional row for the slot.
  bool conditional = false;
  Axis whenAxis = Axis::ndf;
  std::string_view whenValue;
};
const std::vector<TermRow>& termRows();

// Which row computes each slot for a key (nullptr: the slot is not computed). Built once
// per key; the emitter and the reference both walk it.
struct TermPlan {
  std::array<const TermRow*, kSlotCount> rows{};
  const TermRow* operator[](Slot s) const { return rows[static_cast<size_t>(s)]; }
  bool has(Slot s) const { return (*this)[s] != nullptr; }
};
// The key must be valid, and resolved (resolvedFor) when it has a derived parameter
// (clamp=auto): planFor throws std::logic_error otherwise, so an unresolved key cannot
// silently reach the emitter or the reference.
TermPlan planFor(const VariantKey& key);

}  // namespace brdfgen
