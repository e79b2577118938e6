#include "conformance/properties/term_probe.h"

#include "gen/emitter.h"
#include "model/terms.h"

namespace brdfgen::conformance {

std::string termProbeInclude(const VariantKey& requested, Language lang, Precision precision) {
  const VariantKey key = resolvedFor(requested, precision);
  const TermPlan plan = planFor(key);
  const std::string g = plan.has(Slot::G) ? "G" : "V";
  Specialization probe;
  probe.command = "--variant " + key.str() + " (term probe of conformance/properties/term_probe.h)";
  probe.notes = {"TERM PROBE for the property tests, not for engines: brdf_direct returns its terms."};
  probe.entryPoints = {"Entry point: brdf_direct(n, v, l, albedo, roughness, metalness, f0) returning (D, " + g +
                       ", F.x)."};
  probe.expressions[static_cast<size_t>(Slot::spec)] = "real3(D, " + g + ", F.x)";
  probe.dropped[static_cast<size_t>(Slot::Fd)] = true;
  probe.dropped[static_cast<size_t>(Slot::diffuse)] = true;
  return emitInclude(key, {lang, precision, "", probe}).text;
}

}  // namespace brdfgen::conformance
