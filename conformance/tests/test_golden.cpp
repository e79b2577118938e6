// Golden files (gen/golden.h, docs/golden.md): golden/ holds exactly what the generator
// emits today for every preset x language x precision, and `brdfgen golden` checks and
// rewrites them without touching files outside its naming scheme.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "conformance/tests/cli_runner.h"
#include "gen/golden.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;
using testing::runCli;
using testing::slurp;

constexpr const char* kCommand = "build/bin/brdfgen golden --update golden";
const std::string kUpdate =
    std::string("if the change is intended, regenerate with: ") + kCommand + " (docs/golden.md)";

TEST(Golden, CommittedFilesMatchTheGenerator) {
  const fs::path dir(BRDFGEN_GOLDEN_DIR);
  for (const GoldenFile& g : goldenFiles()) {
    const fs::path path = dir / g.name;
    if (!fs::exists(path)) {
      ADD_FAILURE() << "missing golden file golden/" << g.name << "; generate it with: " << kCommand;
      continue;
    }
    if (auto d = firstDifference(slurp(path.string()), goldenText(g)))
      ADD_FAILURE() << "golden/" << g.name << " differs from the generator at line " << d->line
                    << "\n  golden:    " << d->expected << "\n  generated: " << d->actual << "\n"
                    << kUpdate;
  }
}

TEST(Golden, NoStaleFiles) {
  std::set<std::string> expected;
  for (const auto& g : goldenFiles()) expected.insert(g.name);
  if (!fs::is_directory(BRDFGEN_GOLDEN_DIR))
    GTEST_FAIL() << "no directory " << BRDFGEN_GOLDEN_DIR << "; create it with: " << kCommand;
  for (const auto& e : fs::directory_iterator(BRDFGEN_GOLDEN_DIR)) {
    const std::string file = e.path().filename().string();
    if (goldenPresetOf(file)) {
      EXPECT_TRUE(expected.count(file)) << "golden/" << file << " belongs to no preset; " << kUpdate;
    }
  }
}

TEST(Golden, TextIsWhatEmitWrites) {
  for (const GoldenFile& g : goldenFiles()) {
    const auto r = runCli("emit --preset " + g.presetName + " --lang " + std::string(name(g.lang)) + " --precision " +
                          std::string(name(g.precision)));
    EXPECT_EQ(r.status, 0) << g.name << ": " << r.err;
    EXPECT_EQ(r.out, goldenText(g)) << g.name;
  }
}

TEST(Golden, NamingScheme) {
  EXPECT_EQ(goldenFileName("lecture", Language::hlsl, Precision::fp16), "lecture.hlsl.fp16.hlsl");
  EXPECT_EQ(goldenPresetOf("filament-mobile.glsl.fp32.glsl"), "filament-mobile");
  EXPECT_EQ(goldenPresetOf("ue4.hlsl.fp16.hlsl"), "ue4");
  for (const char* other : {"README.md", "lecture.glsl.fp32.hlsl", "lecture.glsl.fp64.glsl", ".glsl.fp32.glsl",
                            "a.b.glsl.fp32.glsl", ".lecture.glsl.fp32.glsl.tmp42", "lecture.glsl"})
    EXPECT_EQ(goldenPresetOf(other), std::nullopt) << other;
}

TEST(Golden, FirstDifferenceAndExcerpt) {
  EXPECT_EQ(firstDifference("a\nb\n", "a\nb\n"), std::nullopt);
  const auto d = firstDifference("a\nb\nc\n", "a\nB\nc\n");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->line, 2u);
  EXPECT_EQ(d->expected, "b");
  EXPECT_EQ(d->actual, "B");
  EXPECT_EQ(firstDifference("a\n", "a\nb\n")->expected, "");
  EXPECT_EQ(firstDifference("a", "a\n")->expected, "<end of file>");
  EXPECT_EQ(diffExcerpt("1\n2\n3\n4\n5\nold\n6\n7\n8\n9\n", "1\n2\n3\n4\n5\nnew\nnewer\n6\n7\n8\n9\n", "x", "y"),
            "--- x\n+++ y\n@@ -3,7 +3,8 @@\n 3\n 4\n 5\n-old\n+new\n+newer\n 6\n 7\n 8\n");
  EXPECT_EQ(diffExcerpt("same", "same", "x", "y"), "");
  // Two separate changes: the first hunk ends where the texts agree again.
  EXPECT_EQ(diffExcerpt("a\nb\nc\nd\ne\nf\ng\nh\ni\n", "a\nB\nc\nd\ne\nf\ng\nH\ni\n", "x", "y"),
            "--- x\n+++ y\n@@ -1,5 +1,5 @@\n a\n-b\n+B\n c\n d\n e\n(more differences after line 5 not shown)\n");
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("brdfgen-golden-" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(GoldenCli, UpdateThenCheckRoundTrips) {
  TempDir t;
  const std::string dir = t.path.string();
  write(t.path / "stale.glsl.fp32.glsl", "old preset\n");
  write(t.path / "README.md", "not a golden file\n");
  write(t.path / "notes.glsl", "not a golden file either\n");
  auto r = runCli("golden --update " + dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_FALSE(fs::exists(t.path / "stale.glsl.fp32.glsl"));
  EXPECT_TRUE(fs::exists(t.path / "README.md"));
  EXPECT_TRUE(fs::exists(t.path / "notes.glsl"));
  for (const GoldenFile& g : goldenFiles()) EXPECT_EQ(slurp((t.path / g.name).string()), goldenText(g)) << g.name;
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(t.path)) ++files;
  EXPECT_EQ(files, goldenFiles().size() + 2) << "temporary files left behind?";

  r = runCli("golden --check " + dir);
  EXPECT_EQ(r.status, 0) << r.out << r.err;

  // A changed line: --check names the file and shows the line in a diff; --update restores it.
  const GoldenFile g = goldenFiles().front();
  std::string text = goldenText(g);
  const size_t at = text.find("brdf_direct(");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "brdf_direkt");
  write(t.path / g.name, text);
  write(t.path / "gone.hlsl.fp16.hlsl", "x\n");
  r = runCli("golden --check " + dir);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("differs: " + (t.path / g.name).string()), std::string::npos) << r.out;
  const std::string original = goldenText(g);
  const size_t lineStart = original.rfind('\n', at) + 1;
  const std::string line = original.substr(lineStart, original.find('\n', at) - lineStart);
  // "-": the committed (edited) line, "+": what the generator writes.
  EXPECT_NE(r.out.find("\n-" + line.substr(0, at - lineStart) + "brdf_direkt"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n+" + line + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stale: " + (t.path / "gone.hlsl.fp16.hlsl").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("golden --update " + dir), std::string::npos) << r.out;
  r = runCli("golden --update " + dir);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(slurp((t.path / g.name).string()), goldenText(g));
  EXPECT_FALSE(fs::exists(t.path / "gone.hlsl.fp16.hlsl"));

  fs::remove(t.path / g.name);
  r = runCli("golden --check " + dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("missing: " + (t.path / g.name).string()), std::string::npos) << r.out;
}

TEST(GoldenCli, BadUse) {
  auto r = runCli("golden --check /nonexistent/brdfgen-golden");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(runCli("golden").status, 2);
  EXPECT_EQ(runCli("golden --check a --update b").status, 2);
}

}  // namespace
}  // namespace brdfgen
