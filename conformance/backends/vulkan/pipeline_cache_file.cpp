#include "conformance/backends/vulkan/pipeline_cache_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

#include "gen/input_file.h"

namespace brdfgen::backends::vk {
namespace fs = std::filesystem;
namespace {

std::optional<std::string> gCacheDir;  // setCacheDir
std::mutex gCacheDirMutex;

}  // namespace

void setCacheDir(std::optional<std::string> dir) {
  std::lock_guard lock(gCacheDirMutex);
  gCacheDir = std::move(dir);
}

std::optional<std::string> cacheDir() {
  std::lock_guard lock(gCacheDirMutex);
  return gCacheDir;
}

std::vector<fs::path> cacheFiles(const VkPhysicalDeviceProperties& props) {
  std::string uuid;
  for (uint8_t byte : props.pipelineCacheUUID) uuid += fmt::format("{:02x}", byte);
  const std::string name = fmt::format("vk-pipeline-cache-{}.bin", uuid);
  std::vector<fs::path> files;
  const std::optional<std::string> dir = cacheDir();
  if (dir) {
    if (!dir->empty()) files.push_back(fs::path(*dir) / name);
    return files;
  }
  // The XDG spec says relative values are invalid and must be ignored.
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && xdg[0] == '/')
    files.push_back(fs::path(xdg) / "brdfgen" / name);
  if (const char* home = std::getenv("HOME"); home && home[0] == '/')
    files.push_back(fs::path(home) / ".cache" / "brdfgen" / name);
  return files;
}

// Drivers are supposed to reject foreign cache data, but not all do it gracefully, so
// only data whose header names this very device is handed over. "" when it does; else why not.
std::string cacheMismatch(const std::vector<char>& data, const VkPhysicalDeviceProperties& props) {
  VkPipelineCacheHeaderVersionOne header;
  if (data.size() < sizeof header) return fmt::format("{} bytes, shorter than a cache header", data.size());
  std::memcpy(&header, data.data(), sizeof header);
  if (header.headerSize < sizeof header || header.headerSize > data.size())
    return fmt::format("its header size {} is not a version-one header's", header.headerSize);
  if (header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
    return fmt::format("header version {}, not {}", static_cast<int>(header.headerVersion),
                       static_cast<int>(VK_PIPELINE_CACHE_HEADER_VERSION_ONE));
  if (header.vendorID != props.vendorID || header.deviceID != props.deviceID)
    return fmt::format("it is device 0x{:x}:0x{:x}'s, this is 0x{:x}:0x{:x}", header.vendorID, header.deviceID,
                       props.vendorID, props.deviceID);
  if (std::memcmp(header.pipelineCacheUUID, props.pipelineCacheUUID, VK_UUID_SIZE))
    return "its pipelineCacheUUID is another driver build's";
  return "";
}

std::vector<char> readCache(const std::vector<fs::path>& files, const VkPhysicalDeviceProperties& props,
                            bool noteMismatch) noexcept {
  for (const fs::path& file : files) {
    std::string why;
    try {
      const std::optional<std::string> bytes = readInputFileIfExists(file.string(), InputKind::pipelineData);
      if (!bytes) continue;
      std::vector<char> data(bytes->begin(), bytes->end());
      why = cacheMismatch(data, props);
      if (why.empty()) return data;
      why = file.string() + ": " + why;
    } catch (const std::exception& e) {  // unreadable, not a regular file, too large: an empty cache
      why = e.what();
    }
    if (noteMismatch)
      fmt::print(stderr, "brdfgen: note: ignoring pipeline cache {}; starting with an empty one\n", why);
  }
  return {};
}

bool writeAtomically(const fs::path& file, const std::vector<char>& data, const void* writer) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) return false;
  fs::path temp = file;
  temp += fmt::format(".{}-{}.tmp", static_cast<long>(getpid()), writer);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      return false;
    }
  }
  fs::rename(temp, file, ec);
  if (ec) fs::remove(temp, ec);
  return !ec;
}

}  // namespace brdfgen::backends::vk
