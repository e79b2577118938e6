#include "cli/file_options.h"

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "gen/io.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace {

std::mutex gMutex;
std::map<const CLI::Option*, FileRole>& roles() {
  static std::map<const CLI::Option*, FileRole> r;
  return r;
}

// The identity of what is at `path` after following links: its device and inode, or for a
// path not there yet its absolute, normalized spelling (two such spellings of one new file
// are still the same output).
struct Identity {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string path;
  bool operator==(const Identity& o) const {
    return exists == o.exists && (exists ? dev == o.dev && ino == o.ino : path == o.path);
  }
};

Identity identityOf(const std::string& path) {
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return id;
  }
  std::error_code ec;
  id.path = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();
  return id;
}

struct Given {
  std::string option, path;
  FileRole role;
};

std::vector<Given> givenFiles(const CLI::App& cmd) {
  std::vector<Given> out;
  std::lock_guard<std::mutex> lock(gMutex);
  for (const CLI::Option* opt : cmd.get_options()) {
    const auto it = roles().find(opt);
    if (it == roles().end() || opt->count() == 0) continue;
    for (const std::string& path : opt->results())
      if (!path.empty()) out.push_back({opt->get_name(), path, it->second});
  }
  return out;
}

bool isOutput(FileRole r) { return r == FileRole::outputFile || r == FileRole::outputDir; }

}  // namespace

CLI::Option* fileOption(CLI::Option* opt, FileRole role) {
  std::lock_guard<std::mutex> lock(gMutex);
  roles()[opt] = role;
  return opt;
}

void forgetFileOptions() {
  std::lock_guard<std::mutex> lock(gMutex);
  roles().clear();
}

std::optional<FileRole> fileRole(const CLI::Option* opt) {
  std::lock_guard<std::mutex> lock(gMutex);
  const auto it = roles().find(opt);
  if (it == roles().end()) return std::nullopt;
  return it->second;
}

void checkFileOptions(const CLI::App& cmd) {
  const std::vector<Given> given = givenFiles(cmd);
  std::vector<Identity> ids;
  for (const Given& g : given) ids.push_back(identityOf(g.path));
  for (size_t i = 0; i < given.size(); ++i) {
    if (!isOutput(given[i].role)) continue;
    for (size_t j = 0; j < given.size(); ++j) {
      if (j == i || !(ids[i] == ids[j])) continue;
      if (!isOutput(given[j].role))
        throw UserError(given[i].option + " " + given[i].path + " is the file " + given[j].option + " " +
                        given[j].path + " reads; writing it would destroy the input: choose another " +
                        given[i].option);
      if (j < i)
        throw UserError(given[j].option + " and " + given[i].option + " name the same file (" + given[i].path +
                        "); give each output its own path");
    }
  }
  // Every output target, before any work: a run never ends in an unwritable target.
  for (const Given& g : given) {
    if (g.role == FileRole::outputFile) requireOutputFile(g.path);
    if (g.role == FileRole::outputDir) requireOutputDirectory(g.path);
  }
}

}  // namespace brdfgen::cli
