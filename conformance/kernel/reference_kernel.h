// The check kernel's host implementation for the cpu backend: the reference model in
// double, rounded to the variant's format as a device would store its result.
#pragma once
#include "conformance/backends/backend.h"
#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::conformance {

backends::KernelSource referenceKernel(const VariantKey& key, Precision precision, const std::string& label);

}  // namespace brdfgen::conformance
