#include "model/terms.h"

#include <array>
#include <cctype>
#include <stdexcept>

namespace brdfgen {

std::string_view name(Slot s) {
  static constexpr std::array<std::string_view, kSlotCount> names = {
      "NdotL", "NdotV", "r", "alpha", "a2", "D", "f90", "F", "G", "V", "spec", "Fd", "diffuse"};
  return names[static_cast<size_t>(s)];
}

namespace {
constexpr std::string_view templateOrNone(std::string_view t) { return t == "NONE" ? "" : t; }
}  // namespace

const std::vector<TermRow>& termRows() {
  static const std::vector<TermRow> rows = {
#define BRDF_TERM(axis, value, tmpl, slot, expr) \
  TermRow{__LINE__, Axis::axis, value, templateOrNone(#tmpl), Slot::slot, #expr, true, false, Axis::ndf, ""},
#define BRDF_VALUE(axis, value) TermRow{__LINE__, Axis::axis, value, "", Slot::NdotV, "", false, false, Axis::ndf, ""},
#define BRDF_TERM_WHEN(axis, value, when_axis, when_value, tmpl, slot, expr) \
  TermRow{__LINE__, Axis::axis, value, templateOrNone(#tmpl), Slot::slot,    \
          #expr,    true,       true,  Axis::when_axis,       when_value},
#include "model/terms.def"
#undef BRDF_TERM_WHEN
#undef BRDF_VALUE
#undef BRDF_TERM
  };
  return rows;
}

namespace {
// Whether a terms.def expression names `local` as a whole identifier.
bool readsLocal(std::string_view expression, std::string_view local) {
  auto identifierChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t at = expression.find(local); at != std::string_view::npos; at = expression.find(local, at + 1)) {
    const size_t end = at + local.size();
    if ((at == 0 || !identifierChar(expression[at - 1])) &&
        (end == expression.size() || !identifierChar(expression[end])))
      return true;
  }
  return false;
}
}  // namespace

TermPlan planFor(const VariantKey& key) {
  if (!isResolved(key)) throw std::logic_error("planFor needs a resolved key (resolvedFor): " + key.str());
  TermPlan plan;
  // Unconditional rows first, then the conditional ones that apply, which replace them.
  for (const bool conditional : {false, true})
    for (const TermRow& row : termRows()) {
      if (!row.computes || row.conditional != conditional || key[row.axis].value != row.value) continue;
      if (row.conditional && key[row.whenAxis].value != row.whenValue) continue;
      plan.rows[static_cast<size_t>(row.slot)] = &row;
    }
  // The specular assembly decides how G enters: folded into a visibility term V (its expression
  // reads V), or as G. Read from the row itself, so a new V-form denominator needs no list here.
  const bool visibility = readsLocal(plan[Slot::spec]->expression, "V");
  plan.rows[static_cast<size_t>(visibility ? Slot::G : Slot::V)] = nullptr;
  return plan;
}

}  // namespace brdfgen
