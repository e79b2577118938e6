// Every file option of every command, enumerated from the CLI definition itself (cli/commands.h
// defineCommands, the options tagged by cli/file_options.h): each input is fed a FIFO, a device,
// a directory and an empty file; each output a FIFO, a directory and the path of one of the
// run's inputs; two outputs of one run get one path. Each must be exit 2, one line on stderr,
// within a time bound, with nothing written and nothing lost. An option added with a tag is
// covered here without a new test; a new command needs its line in kRest (the test says so).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/scratch_dir.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;
using cli::FileRole;

// A refusal takes well under a second; a hang is stopped by `timeout` at kHang.
constexpr int kHangSeconds = 60;
constexpr double kBoundSeconds = 30;

struct FileOpt {
  std::string command, flag;  // flag: "--scene", or "" for a positional argument
  FileRole role;
};

// The file options of every command, from the definition.
std::vector<FileOpt> fileOptions() {
  CLI::App app;
  cli::Runner run;
  cli::defineCommands(app, run);
  std::vector<FileOpt> out;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    for (const CLI::Option* opt : sub->get_options()) {
      const auto role = cli::fileRole(opt);
      if (!role) continue;
      std::string flag = opt->get_lnames().empty() ? "" : "--" + opt->get_lnames().front();
      if (flag.empty() && !opt->get_snames().empty()) flag = "-" + opt->get_snames().front();
      out.push_back({sub->get_name(), flag, *role});
    }
  return out;
}

class FileOptions : public testing::ScratchDirTest {
 protected:
  FileOptions() : ScratchDirTest("file-options") {}
  void SetUp() override {
    ScratchDirTest::SetUp();
    fs::create_directories(dir_ / "fixtures");
    // Valid inputs of each kind, so that only the option under test is wrong.
    const auto lecture =
        testing::runCli("emit --preset lecture --lang glsl --precision fp32 -o " + fixture("inc.glsl"));
    ASSERT_EQ(lecture.status, 0) << lecture.err;
    fs::copy_file(fs::path(BRDFGEN_SOURCE_DIR) / "docs/examples/sun-dielectrics.toml", fixture("scene.toml"));
    std::ofstream(fixture("variants.txt")) << "lecture\n";
    const auto shard =
        testing::runCli("compile --limit 2 --lang glsl --precision fp32 --json " + fixture("shard.json"));
    ASSERT_EQ(shard.status, 0) << shard.err;
    fs::create_directories(dir_ / "work");
    fs::create_directories(dir_ / "out");
    ASSERT_EQ(::mkfifo(work("fifo").c_str(), 0666), 0);
    fs::create_directories(work("dir"));
    std::ofstream(work("empty"));
    before_ = snapshot();
  }

  std::string fixture(const std::string& name) const { return (dir_ / "fixtures" / name).string(); }
  std::string work(const std::string& name) const { return (dir_ / "work" / name).string(); }
  std::string out(const std::string& name) const { return (dir_ / "out" / name).string(); }

  // Every path under the test directory with its type and contents: what a refusal must leave.
  std::map<std::string, std::string> snapshot() const {
    std::map<std::string, std::string> s;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      const std::string rel = fs::relative(e.path(), dir_).string();
      struct stat st {};
      ::lstat(e.path().c_str(), &st);
      s[rel] = std::to_string(st.st_mode) + ":" + (S_ISREG(st.st_mode) ? testing::slurp(e.path().string()) : "");
    }
    return s;
  }

  // The rest of a valid command line for `command` (every option it needs, none that conflicts
  // with the file options), with its own outputs under out/; per option where one differs.
  std::string rest(const FileOpt& f) const {
    const std::string emitted = "--preset lecture --lang glsl --precision fp32";
    const std::string quickCheck = emitted + " --vectors 0 --category roughness-zero";
    const std::map<std::string, std::string> perCommand = {
        {"emit", emitted},
        {"check", quickCheck},
        {"compare", "--preset lecture --vectors 1 --rounds 1 --repeats 1 --out " + out("cmp")},
        {"compile", "--limit 2 --lang glsl --precision fp32"},
        {"golden", ""},
        {"identify", "--include " + fixture("inc.glsl")},
        {"merge", fixture("shard.json") + " -o " + out("merged.json")},
        {"properties", emitted + " --vectors 1"},
        {"recommend", "--preset lecture --budget mean-rel:0.05"},
        {"render", emitted + " --out " + out("pictures")},
        {"vectors", "--count 2"},
    };
    const std::map<std::pair<std::string, std::string>, std::string> perOption = {
        {{"emit", "--scene"}, ""},
        {{"emit", "--manifest"}, "--scene " + fixture("scene.toml")},
        {{"compare", "--scene"}, "--vectors 1"},
        {{"compare", "--variants"}, "--vectors 1 --rounds 1 --repeats 1 --out " + out("cmp")},
        {{"compare", "--out"}, "--preset lecture --vectors 1 --rounds 1 --repeats 1"},
        {{"check", "-I"}, quickCheck + " --include " + fixture("inc.glsl")},
        {{"properties", "-I"}, emitted + " --vectors 1 --include " + fixture("inc.glsl")},
        {{"identify", "--include"}, ""},
        {{"merge", ""}, "-o " + out("merged.json")},
        {{"merge", "--output"}, fixture("shard.json")},
        {{"recommend", "--scene"}, "--budget mean-rel:0.05"},
        {{"recommend", "--emit"}, "--scene " + fixture("scene.toml") + " --budget mean-rel:0.05"},
        {{"render", "--scene"}, "--out " + out("pictures")},
        {{"render", "--out"}, emitted},
    };
    if (auto it = perOption.find({f.command, f.flag}); it != perOption.end()) return it->second;
    if (auto it = perCommand.find(f.command); it != perCommand.end()) return it->second;
    ADD_FAILURE() << "brdfgen " << f.command << " has file options (" << f.flag
                  << "): give the rest of a valid command line for it in this test's rest()";
    return "";
  }

  // `brdfgen COMMAND FLAG VALUE REST` must be refused: exit 2, one line naming `mentions`, in
  // bounded time, nothing written and nothing changed.
  void expectRefused(const FileOpt& f, const std::string& value, const std::string& extra = "",
                     const std::string& mentions = "") {
    const std::string args = f.command + " " + rest(f) + " " + extra + " " + f.flag + " '" + value + "'";
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = testing::runCli(args, "timeout " + std::to_string(kHangSeconds));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out << r.err;
    EXPECT_LT(s, kBoundSeconds) << args;
    EXPECT_EQ(testing::lineCount(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(mentions.empty() ? value : mentions), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(snapshot(), before_) << args << ": something was written, replaced or lost";
  }

  bool deviceNode(std::string& path) {
    path = work("null");
    if (fs::exists(path)) return true;
    // A device of our own (the same one as /dev/null): a regression replaces this node, not the machine's.
    if (::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) return false;
    before_ = snapshot();
    return true;
  }

  std::map<std::string, std::string> before_;
};

TEST_F(FileOptions, TheDefinitionTagsEveryFileOption) {
  // The options this test covers: if a command's file option loses its tag, it drops out of
  // every test below silently, so the known ones are listed once here.
  std::set<std::string> found;
  for (const FileOpt& f : fileOptions()) found.insert(f.command + " " + f.flag);
  for (const char* known : {"emit --scene",
                            "emit --manifest",
                            "emit --output",
                            "check --include",
                            "check -I",
                            "check --json",
                            "check --junit",
                            "check --pipeline-cache",
                            "compare --variants",
                            "compare --scene",
                            "compare --out",
                            "compile --json",
                            "compile --junit",
                            "golden --check",
                            "golden --update",
                            "identify --include",
                            "identify -I",
                            "identify --json",
                            "merge ",
                            "merge --output",
                            "properties --include",
                            "properties -I",
                            "properties --json",
                            "properties --junit",
                            "recommend --scene",
                            "recommend --json",
                            "recommend --emit",
                            "render --scene",
                            "render --include",
                            "render --out",
                            "vectors --output"})
    EXPECT_TRUE(found.count(known)) << known << " is not tagged with its FileRole (cli/file_options.h)";
}

TEST_F(FileOptions, EveryInputRefusesAFifoADeviceADirectoryAndAnEmptyFile) {
  std::string dev;
  const bool haveDev = deviceNode(dev);
  for (const FileOpt& f : fileOptions()) {
    if (f.role == FileRole::inputFile) {
      SCOPED_TRACE(f.command + " " + f.flag);
      expectRefused(f, work("fifo"));
      expectRefused(f, "/dev/zero");
      if (haveDev) expectRefused(f, dev);
      expectRefused(f, work("dir"));
      expectRefused(f, work("empty"));
    }
    if (f.role == FileRole::inputDir) {
      SCOPED_TRACE(f.command + " " + f.flag);
      expectRefused(f, work("fifo"));
      expectRefused(f, "/dev/zero");
      expectRefused(f, work("empty"));
    }
  }
}

TEST_F(FileOptions, EveryOutputRefusesAFifoADeviceAndADirectory) {
  std::string dev;
  const bool haveDev = deviceNode(dev);
  for (const FileOpt& f : fileOptions()) {
    if (f.role == FileRole::outputFile) {
      SCOPED_TRACE(f.command + " " + f.flag);
      expectRefused(f, work("fifo"));
      if (haveDev) expectRefused(f, dev);
      expectRefused(f, work("dir"));
      expectRefused(f, out("missing-dir/file"));
    }
    if (f.role == FileRole::outputDir) {
      SCOPED_TRACE(f.command + " " + f.flag);
      expectRefused(f, work("fifo"));
      expectRefused(f, work("empty"));
    }
  }
}

// An output that is one of the run's inputs would destroy it; two outputs on one path would
// keep only one. Both are refused before any work, whatever the spelling (a hard link too).
TEST_F(FileOptions, NoOutputIsAnInputOrAnotherOutput) {
  const std::vector<FileOpt> all = fileOptions();
  std::map<std::string, std::vector<FileOpt>> byCommand;
  for (const FileOpt& f : all) byCommand[f.command].push_back(f);
  // Inputs given on the command line for each input option, valid, so only the clash is wrong.
  const std::map<std::string, std::string> validInput = {{"--include", fixture("inc.glsl")},
                                                         {"--scene", fixture("scene.toml")},
                                                         {"--variants", fixture("variants.txt")},
                                                         {"", fixture("shard.json")}};
  ASSERT_EQ(::link(fixture("inc.glsl").c_str(), work("hardlink.glsl").c_str()), 0);
  before_ = snapshot();
  size_t clashes = 0;
  for (const auto& [command, opts] : byCommand)
    for (const FileOpt& o : opts) {
      if (o.role != FileRole::outputFile) continue;
      for (const FileOpt& i : opts) {
        if (i.role != FileRole::inputFile || !validInput.count(i.flag)) continue;
        SCOPED_TRACE(command + " " + o.flag + " = " + i.flag);
        // The input named by its option, the output naming the same file (once by a hard link).
        const std::string input = validInput.at(i.flag);
        const std::string given = i.flag.empty() ? input : i.flag + " " + input;
        FileOpt bare = o;
        const std::string restLine = rest(o);
        if (restLine.find(input) != std::string::npos) {
          expectRefused(bare, input, "", "reads");
        } else {
          expectRefused(bare, input, given, "reads");
          if (i.flag == "--include") expectRefused(bare, work("hardlink.glsl"), given, "reads");
        }
        ++clashes;
      }
      for (const FileOpt& other : opts)
        if (other.role == FileRole::outputFile && other.flag != o.flag && other.flag < o.flag) {
          SCOPED_TRACE(command + " " + o.flag + " = " + other.flag);
          expectRefused(o, out("same.json"), other.flag + " " + out("same.json"), "same file");
          ++clashes;
        }
    }
  EXPECT_GE(clashes, 8u) << "the clashes enumerated: fewer than the commands have";
}

}  // namespace
}  // namespace brdfgen
