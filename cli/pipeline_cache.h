// Where `check --full/--limit` keeps compiled pipelines, and its cold/warm projection.
// lavapipe's VkPipelineCache holds nothing (vkGetPipelineCacheData is
// the 32-byte header), but Mesa's on-disk shader cache ($MESA_SHADER_CACHE_DIR, by default
// ~/.cache/mesa_shader_cache) keeps llvmpipe's compiled code: a key whose pipeline is there
// costs a fraction of a cold one. So a run measures in a cache it controls:
//  - without --pipeline-cache: a private, empty directory, removed at the end (every
//    pipeline cold, whatever ~/.cache holds);
//  - with --pipeline-cache DIR: DIR/mesa for Mesa's cache and DIR for brdfgen's own
//    VkPipelineCache file (conformance/backends/vulkan_backend.h), kept between runs, plus
//    DIR/brdfgen-pipelines.txt, the (target, key) pairs whose pipelines earlier runs put
//    there, so a run knows which of its checks were warm.
// Either way both costs are measured on a sample in a fresh private cache (cold, then warm
// after reopening the device), so both projections are printed and labelled.
#pragma once
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "conformance/backends/backend.h"

namespace brdfgen::cli {

class PipelineCacheDir {
 public:
  // Sets MESA_SHADER_CACHE_DIR and the VkPipelineCache location for devices opened from
  // now on; `dir` empty: a private temporary directory. Restores both on destruction.
  explicit PipelineCacheDir(const std::string& dir);
  ~PipelineCacheDir();
  PipelineCacheDir(const PipelineCacheDir&) = delete;
  PipelineCacheDir& operator=(const PipelineCacheDir&) = delete;

  bool kept() const { return !private_; }
  const std::string& dir() const { return dir_; }
  // Reads the index for this device (a foreign or corrupt one is ignored with a note).
  void load(const backends::DeviceInfo& device);
  bool has(const std::string& target, const std::string& key) const { return index_.count({target, key}) > 0; }
  size_t size() const { return index_.size(); }
  void add(const std::string& target, const std::string& key) { index_.insert({target, key}); }
  // Writes the index atomically (kept directories only).
  void save(const backends::DeviceInfo& device) const;

 private:
  std::string dir_;
  bool private_ = false;
  std::optional<std::string> oldMesaDir_;
  std::set<std::pair<std::string, std::string>> index_;
};

}  // namespace brdfgen::cli
