// `brdfgen golden --check DIR | --update DIR`: the committed includes of every preset x
// language x precision (gen/golden.h, docs/golden.md).
#include <fmt/core.h>

#include <filesystem>
#include <set>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "gen/golden.h"
#include "gen/input_file.h"
#include "gen/io.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::cli {

namespace {

namespace fs = std::filesystem;

std::optional<std::string> readIfExists(const fs::path& path) {
  return readInputFileIfExists(path.string(), InputKind::golden);
}

// Files in dir that follow the naming scheme but belong to no current golden file.
std::vector<fs::path> staleFiles(const fs::path& dir) {
  std::set<std::string> expected;
  for (const auto& g : goldenFiles()) expected.insert(g.name);
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (entry.is_regular_file() && goldenPresetOf(file) && !expected.count(file)) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string emitCommand(const GoldenFile& g) {
  return fmt::format("brdfgen emit --preset {} --lang {} --precision {}", g.presetName, name(g.lang),
                     name(g.precision));
}

int check(const std::string& dirName) {
  const fs::path dir(dirName);
  if (!fs::is_directory(dir))
    throw UserError("golden directory " + dirName + " does not exist; create it with: brdfgen golden --update " +
                    dirName);
  const auto files = goldenFiles();
  size_t differ = 0, missing = 0;
  for (const GoldenFile& g : files) {
    const fs::path path = dir / g.name;
    const auto committed = readIfExists(path);
    if (!committed) {
      fmt::print("missing: {} ({})\n", path.string(), emitCommand(g));
      ++missing;
      continue;
    }
    const std::string text = goldenText(g);
    if (*committed == text) continue;
    ++differ;
    fmt::print("differs: {}\n{}", path.string(), diffExcerpt(*committed, text, path.string(), emitCommand(g)));
  }
  const auto stale = staleFiles(dir);
  for (const auto& p : stale)
    fmt::print("stale: {} (preset '{}' no longer exists)\n", p.string(), *goldenPresetOf(p.filename().string()));
  if (differ + missing + stale.size() == 0) {
    fmt::print("golden: all {} files in {} match\n", files.size(), dirName);
    return 0;
  }
  fmt::print(
      "golden: {} of {} files differ, {} missing, {} stale; if the change is intended, update with: "
      "brdfgen golden --update {}\n",
      differ, files.size(), missing, stale.size(), dirName);
  return 1;
}

int update(const std::string& dirName) {
  requireOutputDirectory(dirName);  // before any work
  // As `brdfgen emit`: an include that does not compile is never written (nor is any other).
  const auto files = goldenFiles();
  std::vector<std::string> texts;
  size_t failed = 0;
  for (const GoldenFile& g : files) {
    texts.push_back(goldenText(g));
    try {
      compileInclude(texts.back(), variantUnderTest(presetKey(g.presetName), g.presetName, g.lang, g.precision));
    } catch (const UserError& e) {
      fmt::print("FAIL {}: {}\n", g.name, e.what());
      ++failed;
    }
  }
  if (failed) {
    fmt::print("golden: {} includes do not compile; nothing written\n", failed);
    return 1;
  }
  ensureDirectory(dirName);
  const fs::path dir(dirName);
  // Every changed file as one set (gen/io.h): all of them are renamed into place or none.
  OutputSet set;
  std::vector<std::string> changed;
  for (size_t i = 0; i < files.size(); ++i) {
    const fs::path path = dir / files[i].name;
    if (readIfExists(path) == texts[i]) continue;
    set.add(path.string(), texts[i]);
    changed.push_back(path.string());
  }
  set.commit();
  for (const auto& path : changed) fmt::print("wrote {}\n", path);
  const size_t written = changed.size();
  const auto stale = staleFiles(dir);
  for (const auto& p : stale) {
    std::error_code ec;
    if (!fs::remove(p, ec) && ec)
      throw UserError("cannot remove stale golden file " + p.string() + ": " + ec.message());
    fmt::print("removed {}\n", p.string());
  }
  fmt::print("golden: {} files in {}: {} written, {} unchanged, {} stale removed\n", files.size(), dirName, written,
             files.size() - written, stale.size());
  return 0;
}

}  // namespace

void addGolden(CLI::App& app, Runner& run) {
  auto* cmd =
      app.add_subcommand("golden", "check or rewrite the golden includes (every preset x language x precision)");
  auto checkDir = std::make_shared<std::string>(), updateDir = std::make_shared<std::string>();
  auto* c = fileOption(
      cmd->add_option("--check", *checkDir, "compare DIR with freshly emitted includes; exit 1 on a difference"),
      FileRole::inputDir);
  auto* u = fileOption(
      cmd->add_option("--update", *updateDir,
                      "rewrite DIR's golden files (each atomically) and remove those of presets that no longer "
                      "exist"),
      FileRole::outputDir);
  c->excludes(u);
  cmd->require_option(1);
  cmd->callback([&run, c, checkDir, updateDir] {
    const bool checking = c->count() > 0;
    run = [checking, checkDir, updateDir] { return checking ? check(*checkDir) : update(*updateDir); };
  });
}

}  // namespace brdfgen::cli
