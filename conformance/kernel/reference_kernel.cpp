#include "conformance/kernel/reference_kernel.h"

#include <cstring>

#include "conformance/judge/verdict.h"

namespace brdfgen::conformance {

backends::KernelSource referenceKernel(const VariantKey& requested, Precision precision, const std::string& label) {
  const VariantKey key = resolvedFor(requested, precision);
  backends::KernelSource k;
  k.label = label;
  k.usesFloat16 = precision == Precision::fp16;
  const ref::Format format = ref::formatOf(precision);
  k.host = [key, format, plan = planFor(key)](std::span<const float> in, std::span<float> out, uint32_t count) {
    for (uint32_t i = 0; i < count; ++i) {
      vectors::BrdfInput record;
      std::memcpy(&record, &in[i * vectors::kInputFloats], sizeof record);
      const auto v = referenceValue(plan, key, record);
      for (int c = 0; c < 3; ++c) out[i * 3 + c] = static_cast<float>(ref::roundNearest(v[c], format));
    }
  };
  return k;
}

}  // namespace brdfgen::conformance
