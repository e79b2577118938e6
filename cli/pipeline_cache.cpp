#include "cli/pipeline_cache.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <stdlib.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>

#include "cli/pipeline_index.h"
#include "conformance/backends/vulkan_backend.h"
#include "gen/input_file.h"
#include "gen/io.h"
#include "gen/version.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace fs = std::filesystem;

namespace {
constexpr const char* kIndexName = "brdfgen-pipelines.txt";
constexpr const char* kLockName = "brdfgen-pipelines.lock";

std::string indexHeader(const backends::DeviceInfo& d) {
  return fmt::format("{}\t{}\t{}\t{}\t{}", kIndexMagic, kVersion, d.name, d.driverInfo, d.apiVersion);
}
}  // namespace

PipelineCacheDir::PipelineCacheDir(const std::string& dir) {
  if (dir.empty()) {
    // $TMPDIR (or /tmp): one that is not a directory is bad input, named, not an internal error.
    std::error_code ec;
    const fs::path tmp = fs::temp_directory_path(ec);
    if (ec)
      throw UserError("no directory for temporary files (" + ec.message() + "); set TMPDIR to a writable directory");
    std::string pattern = (tmp / "brdfgen-pipelines-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw UserError("cannot create a private pipeline cache directory in " + tmp.string() + ": " +
                      std::strerror(errno) + "; set TMPDIR to a writable directory");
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

namespace {
// The index's (target, key) pairs, nullopt when the file is absent, foreign or malformed
// (`why` then says which, for a note).
std::optional<IndexEntries> readIndex(const fs::path& file, const std::string& header, std::string& why) {
  const std::optional<std::string> text = readInputFileIfExists(file.string(), InputKind::pipelineIndex);
  if (!text) return std::nullopt;
  return parseIndex(*text, header, why);
}

// An exclusive flock on DIR/brdfgen-pipelines.lock while held: runs that share a cache merge
// their index under it, so none loses another's entries.
class IndexLock {
 public:
  explicit IndexLock(const fs::path& dir) {
    const std::string path = (dir / kLockName).string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0666);
    if (fd_ < 0)
      throw UserError("--pipeline-cache: cannot open " + path + ": " + std::strerror(errno) +
                      "; give a writable cache directory");
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) {
        const int err = errno;
        ::close(fd_);
        throw UserError("--pipeline-cache: cannot lock " + path + ": " + std::strerror(err));
      }
  }
  ~IndexLock() { ::close(fd_); }  // closing releases the lock
  IndexLock(const IndexLock&) = delete;
  IndexLock& operator=(const IndexLock&) = delete;

 private:
  int fd_ = -1;
};
}  // namespace

void PipelineCacheDir::load(const backends::DeviceInfo& device) {
  index_.clear();
  if (private_) return;
  const fs::path file = fs::path(dir_) / kIndexName;
  std::string why;
  if (auto entries = readIndex(file, indexHeader(device), why)) {
    index_ = std::move(*entries);
    return;
  }
  if (!why.empty())
    fmt::print(stderr, "brdfgen: note: ignoring {}: {}; every pipeline counts as cold\n", file.string(), why);
}

void PipelineCacheDir::save(const backends::DeviceInfo& device) const {
  if (private_) return;
  const fs::path file = fs::path(dir_) / kIndexName;
  // Read, merge and replace under the lock: what another run saved since this one loaded is kept.
  IndexLock lock{fs::path(dir_)};
  std::string why;
  IndexEntries merged = index_;
  if (auto onDisk = readIndex(file, indexHeader(device), why)) merged.insert(onDisk->begin(), onDisk->end());
  writeFileAtomically(file.string(), formatIndex(indexHeader(device), merged));
}

}  // namespace brdfgen::cli
