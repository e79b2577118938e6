// Where a device's VkPipelineCache lives between processes, and reading and writing it
// safely: a file is handed to the driver only when its VkPipelineCacheHeaderVersionOne names
// this very device, and it is written atomically. Internal to conformance/backends.
#pragma once
#include <vulkan/vulkan.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace brdfgen::backends::vk {

// setPipelineCacheDir (vulkan_backend.h): nullopt the default places, "" nowhere, else DIR.
void setCacheDir(std::optional<std::string> dir);
std::optional<std::string> cacheDir();

// Candidate cache files for a device, best first; empty when there is nowhere to look.
std::vector<std::filesystem::path> cacheFiles(const VkPhysicalDeviceProperties& props);

// "" when `data` is this device's cache; else why not, in words.
std::string cacheMismatch(const std::vector<char>& data, const VkPhysicalDeviceProperties& props);

// The first candidate that is this device's cache, or nothing. `noteMismatch`: say on stderr
// why a file was ignored (an explicit --pipeline-cache DIR).
std::vector<char> readCache(const std::vector<std::filesystem::path>& files, const VkPhysicalDeviceProperties& props,
                            bool noteMismatch) noexcept;

// Temp file + rename, so a reader (another brdfgen) never sees half a file.
bool writeAtomically(const std::filesystem::path& file, const std::vector<char>& data, const void* writer);

}  // namespace brdfgen::backends::vk
