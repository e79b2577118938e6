#include "gen/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "model/error.h"

namespace brdfgen {

namespace {

constexpr size_t kMiB = size_t{1} << 20;

// What a path is, in words, for "is not a regular file (...)".
std::string kindOf(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

std::string sizeInWords(size_t bytes) {
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

int lineOf(const std::string& text, size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// The text rules: a leading UTF-8 BOM dropped, CRLF to LF, no NUL.
void normalizeText(std::string& text, const std::string& path, const InputKindInfo& info) {
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  size_t out = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
    text[out++] = text[i];
  }
  text.resize(out);
  if (const size_t nul = text.find('\0'); nul != std::string::npos)
    throw UserError(path + ":" + std::to_string(lineOf(text, nul)) + ": not text (a NUL byte); " + info.fix);
}

// nullopt only for ENOENT when `mayBeAbsent`.
std::optional<std::string> read(const std::string& path, InputKind kind, bool mayBeAbsent) {
  const InputKindInfo& info = inputKindInfo(kind);
  const std::string named = std::string(info.what) + " " + path;
  // O_NONBLOCK: opening a FIFO does not wait for a writer (and is then refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT && mayBeAbsent) return std::nullopt;
    throw UserError("cannot read " + named + ": " + std::strerror(err) + "; " + info.fix);
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw UserError("cannot read " + named + ": " + std::strerror(err) + "; " + info.fix);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    if (S_ISDIR(st.st_mode)) throw UserError(named + " is a directory; " + info.fix);
    throw UserError(named + " is not a regular file (" + kindOf(st.st_mode) + "); " + info.fix);
  }
  const auto tooLarge = [&] {
    return UserError(named + " is larger than " + sizeInWords(info.maxBytes) + "; is it the right file? " + info.fix);
  };
  if (static_cast<uint64_t>(st.st_size) > info.maxBytes) {
    ::close(fd);
    throw tooLarge();
  }
  // Read at most the cap + 1 (to see a file that grew since fstat): never more.
  std::string text(std::min(info.maxBytes, static_cast<size_t>(st.st_size)) + 1, '\0');
  size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (text.size() > info.maxBytes) break;
      text.resize(std::min(info.maxBytes + 1, text.size() * 2));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw UserError("cannot read " + named + ": " + std::strerror(err) + "; " + info.fix);
    }
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  if (got > info.maxBytes) throw tooLarge();
  text.resize(got);
  if (info.text) normalizeText(text, path, info);
  return text;
}

}  // namespace

const InputKindInfo& inputKindInfo(InputKind kind) {
  // Each cap is far above what brdfgen writes or a user writes by hand for that kind, and far
  // below what would exhaust a machine's memory.
  static const InputKindInfo kInfo[] = {
      // an include of a BRDF is a few KiB (gen/include_file.h: kMaxIncludeBytes)
      {"include", 1 * kMiB, true, "give the path of your GLSL or HLSL include"},
      // a scene holds at most 64 lights
      {"scene file", 1 * kMiB, true, "give the path of a scene file (TOML, docs/scenes.md)"},
      // a shard of the whole key space: a few hundred bytes per check
      {"shard results", 1024 * kMiB, true, "give the files `check --json FILE` or `compile --json FILE` wrote"},
      // one preset name or key per line
      {"variants file", 16 * kMiB, true, "give a file with one preset name or variant key per line"},
      // an emitted include (the largest golden file is tens of KiB)
      {"golden file", 16 * kMiB, false, "remove it or run brdfgen golden --update"},
      // one line per (target, key) of the key space
      {"pipeline cache index", 1024 * kMiB, true, "remove it (the next run rebuilds it)"},
      // a driver's VkPipelineCache data
      {"pipeline cache", 1024 * kMiB, false, "remove it (the next run rebuilds it)"},
  };
  return kInfo[static_cast<int>(kind)];
}

std::string readInputFile(const std::string& path, InputKind kind) { return *read(path, kind, false); }

std::optional<std::string> readInputFileIfExists(const std::string& path, InputKind kind) {
  return read(path, kind, true);
}

}  // namespace brdfgen
