#include "cli/pipeline_cache.h"

#include <fmt/core.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "conformance/backends/vulkan_backend.h"
#include "gen/io.h"
#include "gen/version.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace fs = std::filesystem;

namespace {
constexpr const char* kIndexName = "brdfgen-pipelines.txt";
constexpr const char* kIndexMagic = "brdfgen-pipeline-index 1";

std::string indexHeader(const backends::DeviceInfo& d) {
  return fmt::format("{}\t{}\t{}\t{}\t{}", kIndexMagic, kVersion, d.name, d.driverInfo, d.apiVersion);
}
}  // namespace

PipelineCacheDir::PipelineCacheDir(const std::string& dir) {
  if (dir.empty()) {
    std::string pattern = (fs::temp_directory_path() / "brdfgen-pipelines-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw UserError("cannot create a private pipeline cache directory in " + fs::temp_directory_path().string());
    dir_ = pattern;
    private_ = true;
  } else {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw UserError("--pipeline-cache " + dir + ": exists and is not a directory");
    ensureDirectory(dir);
    dir_ = dir;
  }
  if (const char* old = std::getenv("MESA_SHADER_CACHE_DIR")) oldMesaDir_ = old;
  // Mesa reads it when the device is created: before any Vulkan instance of this scope.
  setenv("MESA_SHADER_CACHE_DIR", (fs::path(dir_) / "mesa").string().c_str(), 1);
  backends::setPipelineCacheDir(private_ ? std::string() : dir_);
}

PipelineCacheDir::~PipelineCacheDir() {
  if (oldMesaDir_)
    setenv("MESA_SHADER_CACHE_DIR", oldMesaDir_->c_str(), 1);
  else
    unsetenv("MESA_SHADER_CACHE_DIR");
  backends::setPipelineCacheDir(std::nullopt);
  if (private_) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

void PipelineCacheDir::load(const backends::DeviceInfo& device) {
  index_.clear();
  if (private_) return;
  const fs::path file = fs::path(dir_) / kIndexName;
  std::error_code ec;
  if (!fs::exists(file, ec)) return;
  std::ifstream in(file);
  std::string header, line;
  std::getline(in, header);
  if (header != indexHeader(device)) {
    fmt::print(stderr, "brdfgen: note: ignoring {}: {}; every pipeline counts as cold\n", file.string(),
               header.rfind(kIndexMagic, 0) == 0 ? "it was written by another brdfgen version or for another device"
                                                 : "not a brdfgen pipeline index");
    return;
  }
  std::set<std::pair<std::string, std::string>> entries;
  while (std::getline(in, line)) {
    const size_t tab = line.find('\t');
    if (tab == std::string::npos || line.find('\t', tab + 1) != std::string::npos) {
      fmt::print(stderr, "brdfgen: note: ignoring {}: a malformed line; every pipeline counts as cold\n",
                 file.string());
      return;
    }
    entries.insert({line.substr(0, tab), line.substr(tab + 1)});
  }
  index_ = std::move(entries);
}

void PipelineCacheDir::save(const backends::DeviceInfo& device) const {
  if (private_) return;
  std::string text = indexHeader(device) + "\n";
  for (const auto& [target, key] : index_) text += target + "\t" + key + "\n";
  writeFileAtomically((fs::path(dir_) / kIndexName).string(), text);
}

}  // namespace brdfgen::cli
