// The kernel ABI's one list: the push block every kernel around an include declares, as the
// C++ side fills it (vulkan/context.h's PushConstants) and as conformance/kernel/abi.cpp spells
// it in every language. backend.h says what each field means.
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

namespace brdfgen::backends {

#define BRDFGEN_PUSH_FIELDS(X) X(count) X(seed) X(base)

struct PushConstants {
#define BRDFGEN_PUSH_MEMBER(f) uint32_t f;
  BRDFGEN_PUSH_FIELDS(BRDFGEN_PUSH_MEMBER)
#undef BRDFGEN_PUSH_MEMBER
};

inline constexpr std::array<std::string_view, sizeof(PushConstants) / sizeof(uint32_t)> kPushFields = {
#define BRDFGEN_PUSH_NAME(f) #f,
    BRDFGEN_PUSH_FIELDS(BRDFGEN_PUSH_NAME)
#undef BRDFGEN_PUSH_NAME
};

// The fragment check kernel's push block: vector i is pixel (i % width, i / width) of a
// width-wide target, `count` of them real (a draw is never split, so no base; no seed).
// Vulkan's push constants; GL ES's uniforms brdf_push_count, brdf_push_width.
#define BRDFGEN_FRAGMENT_PUSH_FIELDS(X) X(count) X(width)

struct FragmentPushConstants {
#define BRDFGEN_PUSH_MEMBER(f) uint32_t f;
  BRDFGEN_FRAGMENT_PUSH_FIELDS(BRDFGEN_PUSH_MEMBER)
#undef BRDFGEN_PUSH_MEMBER
};

inline constexpr std::array<std::string_view, sizeof(FragmentPushConstants) / sizeof(uint32_t)> kFragmentPushFields = {
#define BRDFGEN_PUSH_NAME(f) #f,
    BRDFGEN_FRAGMENT_PUSH_FIELDS(BRDFGEN_PUSH_NAME)
#undef BRDFGEN_PUSH_NAME
};

// The fragment check's target width, the same on every fragment path, so that a vector lands
// on the same pixel on each.
inline constexpr uint32_t kFragmentCheckWidth = 256;

}  // namespace brdfgen::backends
