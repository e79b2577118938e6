#include "gen/include_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "model/error.h"

namespace brdfgen {
namespace fs = std::filesystem;

namespace {

int lineOf(const std::string& text, size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

}  // namespace

std::string readIncludeFile(const std::string& path) {
  // Open first, then look at what was opened (no race between the check and the read);
  // O_NONBLOCK so that opening a FIFO does not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0)
    throw UserError("cannot read include " + path + ": " + std::strerror(errno) +
                    "; give the path of your include file");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    const char* what = S_ISDIR(st.st_mode) ? "a directory" : "not a regular file";
    throw UserError("include " + path + " is " + what + "; give the path of your include file");
  }
  if (static_cast<uint64_t>(st.st_size) > kMaxIncludeBytes) {
    ::close(fd);
    throw UserError("include " + path + " is larger than 1 MiB (" + std::to_string(st.st_size) +
                    " bytes); an include of a BRDF is a few KiB: is it the right file?");
  }
  std::string text(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  // Read at most the cap (+1 to see a file that grew): never more.
  text.resize(kMaxIncludeBytes + 1);
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw UserError("cannot read include " + path + ": " + std::strerror(e));
    }
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  if (got > kMaxIncludeBytes)
    throw UserError("include " + path +
                    " is larger than 1 MiB; an include of a BRDF is a few KiB: is it the right file?");
  text.resize(got);
  if (std::all_of(text.begin(), text.end(), isBlank))
    throw UserError(path + " is empty" + (text.empty() ? std::string() : std::string(" (whitespace only)")) +
                    "; it must define brdf_direct (see README: the include contract)");
  if (const size_t nul = text.find('\0'); nul != std::string::npos)
    throw UserError(path + ":" + std::to_string(lineOf(text, nul)) +
                    ": not text (a NUL byte); give the path of your GLSL or HLSL include");
  return text;
}

std::vector<int> stripVersionLines(std::string& text) {
  std::vector<int> lines;
  size_t start = 0;
  int line = 1;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    size_t i = start;
    while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
    if (i < end && text[i] == '#') {
      ++i;
      while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
      if (text.compare(i, 7, "version") == 0 && (i + 7 == end || isBlank(text[i + 7]))) {
        // Blank it but keep a carriage return if the file has CRLF line ends.
        const size_t keep = end > start && text[end - 1] == '\r' ? end - 1 : end;
        text.erase(start, keep - start);
        end = start + (end - keep);
        lines.push_back(line);
      }
    }
    start = end + 1;
    ++line;
  }
  return lines;
}

UserInclude loadUserInclude(const std::string& path, const std::vector<std::string>& dirs) {
  UserInclude u;
  u.path = path;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec))
      throw UserError("-I " + d + ": not a directory; -I takes a directory your include's #include files are in");
  }
  u.dirs = dirs;
  u.text = readIncludeFile(path);
  for (int line : stripVersionLines(u.text))
    u.notes.push_back(path + ":" + std::to_string(line) +
                      ": note: #version line ignored: an include has none (the check kernel declares #version)");
  return u;
}

IncludeResolver::IncludeResolver(std::string topFile, std::vector<std::string> dirs)
    : top_(std::move(topFile)), dirs_(std::move(dirs)) {
  std::error_code ec;
  const fs::path canon = fs::weakly_canonical(top_, ec);
  chain_.push_back(ec ? top_ : canon.string());
}

IncludeResolver::Resolved IncludeResolver::resolve(const std::string& name, int depth) {
  Resolved r;
  if (depth < 1) depth = 1;
  if (depth > kMaxIncludeDepth) {
    r.error = "#include \"" + name + "\" nested more than " + std::to_string(kMaxIncludeDepth) +
              " deep; does a file include itself? (guard it with #ifndef)";
    return r;
  }
  const fs::path rel(name);
  if (name.empty() || rel.is_absolute()) {
    r.error = "#include \"" + name + "\": an absolute path; name the file relative to a -I directory";
    return r;
  }
  if (dirs_.empty()) {
    r.error = "#include \"" + name + "\": no -I directory given; add -I DIR (the directory that holds " + name + ")";
    return r;
  }
  for (const auto& dir : dirs_) {
    std::error_code ec;
    const fs::path base = fs::canonical(dir, ec);
    if (ec) continue;
    const fs::path candidate = fs::weakly_canonical(base / rel, ec);
    if (ec || !fs::exists(candidate, ec)) continue;
    // Inside the directory (after .. and symlinks): the candidate's path starts with base's.
    const auto mismatch = std::mismatch(base.begin(), base.end(), candidate.begin(), candidate.end());
    if (mismatch.first != base.end()) {
      r.error =
          "#include \"" + name + "\" resolves outside -I " + dir + "; only files inside the -I directories are read";
      return r;
    }
    chain_.resize(static_cast<size_t>(depth));  // chain_[0..depth-1]: the files that include this one
    for (size_t i = 0; i < chain_.size(); ++i)
      if (chain_[i] == candidate.string()) {
        r.error = "#include \"" + name + "\" includes itself" +
                  (i + 1 == chain_.size() ? std::string() : " through another file") +
                  "; remove the #include (or guard the file with #ifndef and include it once)";
        return r;
      }
    const std::string shown = (fs::path(dir) / rel).lexically_normal().string();
    try {
      r.text = readIncludeFile(candidate.string());
    } catch (const UserError& e) {
      r.error = "#include \"" + name + "\": " + e.what();
      return r;
    }
    stripVersionLines(r.text);
    r.path = shown;
    chain_.push_back(candidate.string());
    return r;
  }
  std::string where;
  for (const auto& d : dirs_) where += (where.empty() ? "" : ", ") + d;
  r.error = "#include \"" + name + "\" not found in -I " + where + "; check the name or add -I DIR";
  return r;
}

}  // namespace brdfgen
