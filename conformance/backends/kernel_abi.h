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

}  // namespace brdfgen::backends
