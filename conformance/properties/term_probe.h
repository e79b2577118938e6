// The term probe: the variant's own include, specialized (gen/emitter.h's Specialization)
// so that brdf_direct returns its terms instead of the shading: (D, G, F.x), or (D, V, F.x)
// for the variants that compute the visibility V = G / (4 n.v n.l) instead of G. Every
// local is computed by the same templates and terms.def rows as in the engine include;
// only the last two lines differ. Property tests integrate D and G1 from it on the device.
// The reference's counterpart is ref::brdf_terms (model/brdf_direct.h).
#pragma once
#include <string>

#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::conformance {

std::string termProbeInclude(const VariantKey& key, Language lang, Precision precision);

}  // namespace brdfgen::conformance
