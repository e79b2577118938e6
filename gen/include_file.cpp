#include "gen/include_file.h"

#include <algorithm>
#include <filesystem>

#include "gen/input_file.h"
#include "model/error.h"

namespace brdfgen {
namespace fs = std::filesystem;

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

}  // namespace

std::string readIncludeFile(const std::string& path) {
  std::string text = readInputFile(path, InputKind::include);
  if (std::all_of(text.begin(), text.end(), isBlank))
    throw UserError(path + " is empty" + (text.empty() ? std::string() : std::string(" (whitespace only)")) +
                    "; it must define brdf_direct (see README: the include contract)");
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
