#pragma once
namespace brdfgen {
inline constexpr const char* kVersion = "0.1.0";
}
