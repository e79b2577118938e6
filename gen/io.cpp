#include "gen/io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "model/error.h"

namespace brdfgen {

namespace {

namespace fs = std::filesystem;

// What a path is, in words, for "is <kind>, not a regular file".
std::string kindOf(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

// The file a write to `path` replaces: `path` itself, or for a symbolic link the regular
// file it resolves to. Throws UserError for anything else.
fs::path resolveTarget(const std::string& path);

// The target, once its directory is known to take the temporary a write stages there.
fs::path resolveOutput(const std::string& path) {
  const fs::path target = resolveTarget(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw UserError("cannot write " + path + ": directory " + dir.string() + " is not writable (" +
                    std::strerror(errno) + "); choose a writable location");
  return target;
}

fs::path resolveTarget(const std::string& path) {
  const fs::path target(path);
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT)
      throw UserError("cannot write " + path + ": " + std::strerror(errno) + "; choose a writable location");
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      throw UserError("cannot write " + path + ": directory " + dir.string() + " does not exist; create it first");
    return target;
  }
  if (S_ISREG(st.st_mode)) return target;
  if (S_ISLNK(st.st_mode)) {
    std::error_code ec;
    const fs::path real = fs::canonical(target, ec);
    struct stat rst {};
    if (ec || ::stat(real.c_str(), &rst) != 0)
      throw UserError("cannot write " + path +
                      ": it is a symbolic link to a file that does not exist; remove the "
                      "link or give the file itself");
    if (!S_ISREG(rst.st_mode))
      throw UserError("cannot write " + path + ": it is a symbolic link to " + real.string() + ", " + kindOf(rst) +
                      ", not a regular file; give a regular file");
    return real;
  }
  throw UserError("cannot write " + path + ": it is " + kindOf(st) + ", not a regular file; give a regular file");
}

// --- Temporaries to remove on a signal ---------------------------------------------------
// A fixed table the handler can read without locks: a slot is 0 (free), 1 (being filled)
// or 2 (live); the handler unlinks live files, then removes live directories.
constexpr int kSlots = 256;
struct Slot {
  std::atomic<int> state{0};
  bool directory = false;
  char path[4096] = {};
};
Slot gSlots[kSlots];
std::atomic<bool> gCommitting{false};
std::atomic<int> gPendingSignal{0};

int registerTemporary(const std::string& path, bool directory) {
  if (path.size() >= sizeof(Slot::path)) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!gSlots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
    gSlots[i].directory = directory;
    gSlots[i].state.store(2);
    return i;
  }
  return -1;  // table full: the temporary is still removed on error, only not on a signal
}
void unregisterTemporary(int slot) {
  if (slot >= 0) gSlots[slot].state.store(0);
}

void removeRegisteredTemporaries() {
  for (bool dirs : {false, true})
    for (auto& s : gSlots)
      if (s.state.load() == 2 && s.directory == dirs) dirs ? ::rmdir(s.path) : ::unlink(s.path);
}

extern "C" void onTerminatingSignal(int sig) {
  if (gCommitting.load()) {  // a set is being renamed into place: finish it first
    gPendingSignal.store(sig);
    return;
  }
  removeRegisteredTemporaries();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// A staged set's temporaries: one directory per target directory, one file per target.
class Stage {
 public:
  ~Stage() {  // on error: remove whatever is left
    for (auto& [path, slot] : files_) {
      ::unlink(path.c_str());
      unregisterTemporary(slot);
    }
    for (auto& [dir, d] : dirs_) {
      ::rmdir(d.path.c_str());
      unregisterTemporary(d.slot);
    }
  }
  // A new temporary for `target` (a resolved output path), registered for the signal handler.
  std::string temporaryFor(const fs::path& target, const std::string& shown) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    auto it = dirs_.find(dir.string());
    if (it == dirs_.end()) {
      static std::atomic<unsigned> counter{0};
      const std::string tmp =
          (dir / (".brdfgen-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".tmp")).string();
      if (::mkdir(tmp.c_str(), 0700) != 0)
        throw UserError("cannot write " + shown + ": " + std::strerror(errno) + "; choose a writable location");
      it = dirs_.emplace(dir.string(), Dir{tmp, registerTemporary(tmp, true), 0}).first;
    }
    const std::string file = it->second.path + "/" + std::to_string(it->second.files++);
    files_.emplace_back(file, registerTemporary(file, false));
    return file;
  }
  // After every rename: nothing is left to remove but the (now empty) directories.
  void renamed(size_t i) {
    unregisterTemporary(files_[i].second);
    files_[i] = {"", -1};
  }
  void removeDirectories() {
    for (auto& [dir, d] : dirs_) {
      ::rmdir(d.path.c_str());
      unregisterTemporary(d.slot);
    }
    dirs_.clear();
  }

 private:
  struct Dir {
    std::string path;
    int slot;
    unsigned files;
  };
  std::map<std::string, Dir> dirs_;
  std::vector<std::pair<std::string, int>> files_;
};

[[noreturn]] void writeFailed(const std::string& shown, int err) {
  std::string why = std::strerror(err);
  if (err == ENOSPC || err == EDQUOT) why += " (disk full?)";
  throw UserError("cannot write " + shown + ": " + why + "; choose a writable location");
}

void writeAll(const std::string& file, const std::string& shown, std::string_view contents) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) writeFailed(shown, errno);
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      writeFailed(shown, err);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) writeFailed(shown, errno);
}

}  // namespace

void requireOutputFile(const std::string& path) { resolveOutput(path); }

void requireOutputDirectory(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    throw UserError("cannot write to " + dir + ": it exists and is not a directory; choose another directory");
  while (!p.empty() && !fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  if (!fs::is_directory(p, ec))
    throw UserError("cannot write to " + dir + ": " + p.string() + " is not a directory; choose another directory");
  if (::access(p.c_str(), W_OK) != 0)
    throw UserError("cannot write to " + dir + ": " + p.string() + " is not writable; choose another directory");
}

void OutputSet::add(const std::string& path, std::string contents) { files_.push_back({path, std::move(contents)}); }

void OutputSet::commit(const std::function<void(size_t)>& beforeRename) {
  Stage stage;
  std::vector<fs::path> targets;
  std::vector<std::string> temps;
  for (const auto& f : files_) {
    targets.push_back(resolveOutput(f.path));
    temps.push_back(stage.temporaryFor(targets.back(), f.path));
    writeAll(temps.back(), f.path, f.contents);
    // A file replaced keeps its permissions (a 0640 report stays 0640).
    struct stat st {};
    if (::stat(targets.back().c_str(), &st) == 0 && ::chmod(temps.back().c_str(), st.st_mode & 07777) != 0)
      writeFailed(f.path, errno);
  }
  // Every file is complete: rename them into place with signals held until the last.
  if (beforeRename) beforeRename(0);
  gCommitting.store(true);
  size_t i = 0;
  for (; i < files_.size(); ++i) {
    if (i > 0 && beforeRename) beforeRename(i);
    if (::rename(temps[i].c_str(), targets[i].c_str()) != 0) break;
    stage.renamed(i);
  }
  const int err = errno;
  gCommitting.store(false);
  stage.removeDirectories();
  if (const int sig = gPendingSignal.exchange(0)) onTerminatingSignal(sig);
  if (i < files_.size()) writeFailed(files_[i].path, err);
  files_.clear();
}

void writeFileAtomically(const std::string& path, std::string_view contents) {
  OutputSet set;
  set.add(path, std::string(contents));
  set.commit();
}

void ensureDirectory(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path))
    throw UserError("cannot create directory " + path + ": " +
                    (ec ? ec.message() : "it exists and is not a directory") + "; choose a writable location");
}

void installOutputCleanupOnSignals() {
  struct sigaction sa {};
  sa.sa_handler = onTerminatingSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring
    sigaction(sig, &sa, nullptr);
  }
}

}  // namespace brdfgen
