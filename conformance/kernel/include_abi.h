// The include's side of the kernel ABI: it defines functions only (brdf_direct with the entry
// point's signature) and declares no resource, push constant, input, output, entry point or main
// of its own. Refusals are UserErrors "FILE:LINE: ..." naming the include's line.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "model/syntax.h"

namespace brdfgen::conformance {

// An include that brings its own entry point: main(), or an HLSL entry point attribute.
void rejectEntryPoints(const std::string& text, const std::string& shown);

// Every interface variable of the compiled kernel (`words`) that the kernel does not declare
// itself is the include's: refused, located in the include (`text`, shown as `shown`) or in
// one of its nested files.
void enforceAbi(const std::vector<uint32_t>& words, Language lang, Precision prec, const std::string& text,
                const std::string& shown, const std::vector<std::pair<std::string, std::string>>& nested);

}  // namespace brdfgen::conformance
