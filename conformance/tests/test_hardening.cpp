// Hardening, one test per hostile input: no false pass, no hang, no crash, no replaced
// device file. Every CLI call is bounded by `timeout` so a regression fails instead of hanging.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "conformance/tests/cli_runner.h"
#include "conformance/tests/scratch_dir.h"
#include "gen/io.h"
#include "gen/scene.h"
#include "model/error.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;
using testing::lineCount;
using testing::runCli;

class Hardening : public testing::ScratchDirTest {
 protected:
  Hardening() : ScratchDirTest("hardening") {}
  // Entries of the test directory (temporaries included).
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
};

// Bad input: exit 2, one line naming `mentions`, within 60 s (no hang).
void expectRefused(const std::string& args, const std::string& mentions) {
  const auto r = runCli(args, "timeout 60");
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << args << "\n" << r.err;
  EXPECT_LT(r.err.size(), 400u) << args << "\n" << r.err;
}

bool isFifo(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

// --- Outputs that are not regular files ------------------------------------------------

TEST_F(Hardening, OutputOntoADeviceIsRefusedAndTheDeviceStays) {
  // A character device of our own (the same one as /dev/null), so a regression replaces
  // this node and not the machine's /dev/null.
  const std::string dev = path("null");
  if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) GTEST_SKIP() << "cannot mknod here (not root?)";
  expectRefused("emit --preset lecture -o " + dev, "character device");
  struct stat st {};
  ASSERT_EQ(::lstat(dev.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced";
  EXPECT_EQ(entries(), std::vector<std::string>{"null"});
}

TEST_F(Hardening, OutputOntoAFifoIsRefusedAndTheFifoStays) {
  const std::string fifo = path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0666), 0);
  expectRefused("emit --preset lecture -o " + fifo, "FIFO");
  EXPECT_TRUE(isFifo(fifo));
  EXPECT_EQ(entries(), std::vector<std::string>{"fifo"});
}

TEST_F(Hardening, OutputOntoADirectoryNamesTheRealReason) {
  fs::create_directories(path("out"));
  const auto r = runCli("emit --preset lecture -o " + path("out"), "timeout 60");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory(path("out")));
  EXPECT_EQ(entries(), std::vector<std::string>{"out"});
}

TEST_F(Hardening, ASymlinkIsFollowedAndStaysALink) {
  write("real.glsl", "old\n");
  fs::create_symlink("real.glsl", path("link.glsl"));
  const auto r = runCli("emit --preset lecture -o " + path("link.glsl"), "timeout 60");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(path("link.glsl"))) << "the link was replaced by a file";
  EXPECT_NE(testing::slurp(path("real.glsl")).find("brdf_direct("), std::string::npos);
  EXPECT_EQ(entries(), (std::vector<std::string>{"link.glsl", "real.glsl"}));
}

TEST_F(Hardening, ASymlinkToAFifoOrToNothingIsRefused) {
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0666), 0);
  fs::create_symlink("fifo", path("to-fifo"));
  fs::create_symlink("missing", path("dangling"));
  expectRefused("emit --preset lecture -o " + path("to-fifo"), "FIFO");
  expectRefused("emit --preset lecture -o " + path("dangling"), "does not exist");
  EXPECT_TRUE(fs::is_symlink(path("to-fifo")));
  EXPECT_TRUE(isFifo(path("fifo")));
  EXPECT_TRUE(fs::is_symlink(path("dangling")));
  EXPECT_EQ(entries(), (std::vector<std::string>{"dangling", "fifo", "to-fifo"}));
}

TEST_F(Hardening, ABadJsonPathFailsBeforeAnyWork) {
  fs::create_directories(path("report.json"));
  const auto r = runCli(
      "check --preset lecture --lang glsl --precision fp32 --backend cpu --vectors 10 --json " + path("report.json"),
      "timeout 60");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "") << "the check ran before the output was refused";
  expectRefused("vectors --count 4 -o " + path("report.json"), "is a directory");
  write("file.txt", "x\n");
  expectRefused("golden --update " + path("file.txt"), "it exists and is not a directory");
  expectRefused("compare --preset lecture --out " + path("file.txt"), "not a directory");
}

// --- Numbers range-checked at parse time --------------------------------------------------

TEST(HardeningOptions, NegativeAndHugeCountsAreRefusedNotWrapped) {
  const std::string c = "check --preset lecture --lang glsl --precision fp32 --backend cpu ";
  expectRefused(c + "--vectors -1", "--vectors");
  expectRefused(c + "--vectors 18446744073709551615", "--vectors");
  expectRefused(c + "--vectors 18446744073709551616", "--vectors");
  expectRefused(c + "--seed -1", "--seed");
  expectRefused(c + "--failures -1", "--failures");
  expectRefused("check --limit 3 --jobs -1 --backend cpu", "--jobs");
  expectRefused("vectors --count -1", "--count");
  expectRefused("properties --preset lecture --vectors 0", "--vectors");
  expectRefused("compare --preset lecture --vectors -5", "--vectors");
  expectRefused("compare --preset lecture --rounds 0", "--rounds");
  expectRefused("compile --limit 5 --seed -2", "--seed");
}

TEST(HardeningOptions, LimitZeroIsAShortMessage) {
  expectRefused("check --limit 0", "--limit: 0 is not a whole number in [1, ");
  expectRefused("compile --limit 0", "--limit: 0 is not a whole number in [1, ");
}

TEST(HardeningOptions, TimeoutMustBePositiveSeconds) {
  expectRefused("check --preset lecture --timeout 0", "--timeout");
  expectRefused("check --preset lecture --timeout -3", "--timeout");
  expectRefused("properties --preset lecture --timeout abc", "--timeout");
}

// --- Messages -------------------------------------------------------------------------------

TEST(HardeningMessages, AnUnknownCommandIsNamedWithTheList) {
  expectRefused("frob", "unknown command 'frob'; commands are: emit, list, check");
}

TEST(HardeningMessages, ControlCharactersAreNotEchoedRaw) {
  const auto r = runCli("emit --preset \"$(printf 'le\\033[31mcture\\007\\nx')\"", "timeout 60");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x07'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("le\\x1b[31mcture\\x07\\x0ax"), std::string::npos) << r.err;
}

// --- Scene files ------------------------------------------------------------------------------

constexpr const char* kSceneHead = "preset = \"lecture\"\n[[lights]]\ntype = \"directional\"\n";

TEST(HardeningScene, ValuesOutsideFloat32AreLocated) {
  const std::string light = std::string(kSceneHead) + "direction = [0, 0, -1]\ncolor = [1, 1, 1]\n";
  for (const auto& [text, field] : std::vector<std::pair<std::string, std::string>>{
           {light + "intensity = 1e39\n", "scene.toml:6: lights[0].intensity"},
           {std::string(kSceneHead) + "direction = [0, 0, -1]\ncolor = [1, 3.5e38, 1]\nintensity = 1\n",
            "scene.toml:5: lights[0].color[1]"},
           {"preset = \"lecture\"\n[[lights]]\ntype = \"point\"\nposition = [0, -1e300, 0]\ncolor = [1, 1, 1]\n"
            "intensity = 1\nrange = 2\n",
            "scene.toml:4: lights[0].position[1]"},
           {"preset = \"lecture\"\n[[lights]]\ntype = \"point\"\nposition = [0, 0, 0]\ncolor = [1, 1, 1]\n"
            "intensity = 1\nrange = 1e40\n",
            "scene.toml:7: lights[0].range"}}) {
    try {
      parseScene(text, "scene.toml");
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("32-bit float"), std::string::npos) << e.what();
    }
  }
}

TEST_F(Hardening, DeeplyDottedKeysAreAnErrorNotACrash) {
  std::string key = "a";
  for (int i = 0; i < 50000; ++i) key += ".a";
  write("deep.toml",
        std::string(kSceneHead) + "direction = [0, 0, -1]\ncolor = [1, 1, 1]\nintensity = 1\n" + key + " = 1\n");
  const auto r = runCli("emit --scene " + path("deep.toml"), "timeout 60");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("deep.toml:7:"), std::string::npos) << r.err;
  // and in-process, where a stack overflow would take the test binary down
  EXPECT_THROW(parseScene(testing::slurp(path("deep.toml")), "deep.toml"), UserError);
  std::string nested = "x = ";
  for (int i = 0; i < 100000; ++i) nested += "[";
  EXPECT_THROW(parseScene(nested, "nested.toml"), UserError);
  std::string tables = "x = ";
  for (int i = 0; i < 100000; ++i) tables += "{a=";
  EXPECT_THROW(parseScene(tables, "tables.toml"), UserError);
}

// --- Sets of outputs ---------------------------------------------------------------------------

// Runs a shell command line with the CLI (files over `blocks` KiB cannot be written).
int runLimited(const std::string& args, int blocks) {
  const std::string cmd = "ulimit -f " + std::to_string(blocks) + "; trap '' XFSZ; timeout 60 '" + testing::cliPath() +
                          "' " + args + " >/dev/null 2>&1";
  const int raw = std::system(("bash -c \"" + cmd + "\"").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST_F(Hardening, AnIncludeAndItsManifestAreWrittenTogetherOrNotAtAll) {
  const std::string scene = std::string(BRDFGEN_SOURCE_DIR) + "/docs/examples/indoor.toml";
  // Unlimited: both, and no temporary.
  ASSERT_EQ(runLimited("emit --scene " + scene + " -o " + path("a.glsl") + " --manifest " + path("m.json"), 100000), 0);
  const auto include = fs::file_size(path("a.glsl")), manifest = fs::file_size(path("m.json"));
  fs::remove(path("a.glsl"));
  fs::remove(path("m.json"));
  // The larger one cannot be written (as on a full disk): neither is.
  const int blocks = static_cast<int>(std::min(include, manifest) / 1024 + 1);
  ASSERT_LT(static_cast<uintmax_t>(blocks) * 1024, std::max(include, manifest)) << "sizes too close to tell";
  EXPECT_EQ(runLimited("emit --scene " + scene + " -o " + path("a.glsl") + " --manifest " + path("m.json"), blocks), 2);
  EXPECT_EQ(entries(), std::vector<std::string>{}) << "half a set, or a temporary, was left";
  // A manifest that cannot be written at all: the include is not written either.
  fs::create_directories(path("m.dir"));
  EXPECT_EQ(runLimited("emit --scene " + scene + " -o " + path("a.glsl") + " --manifest " + path("m.dir"), 100000), 2);
  EXPECT_EQ(entries(), std::vector<std::string>{"m.dir"}) << "the include was written without its manifest";
}

// Runs `body` in a child process with the signal cleanup installed; returns its wait status.
template <typename F>
int inChild(F body) {
  const pid_t child = ::fork();
  if (child == 0) {
    installOutputCleanupOnSignals();
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}
bool diedOf(int status, int sig) { return WIFSIGNALED(status) && WTERMSIG(status) == sig; }

TEST_F(Hardening, AnErrorInASetRenamesNothingAndLeavesNoTemporary) {
  OutputSet set;
  set.add(path("p.txt"), "p\n");              // staged first...
  set.add(path("no-such-dir/q.txt"), "q\n");  // ...then this one is refused
  EXPECT_THROW(set.commit(), UserError);
  EXPECT_EQ(entries(), std::vector<std::string>{});
}

TEST_F(Hardening, ASignalBeforeTheRenamesRemovesEveryTemporary) {
  write("b.txt", "old b\n");
  const int status = inChild([&] {
    OutputSet set;
    set.add(path("a.txt"), std::string(1 << 20, 'a'));
    set.add(path("b.txt"), "new b\n");
    set.commit([](size_t renamed) {
      if (renamed == 0) ::raise(SIGINT);  // everything staged, nothing renamed yet
    });
  });
  EXPECT_TRUE(diedOf(status, SIGINT)) << status;
  EXPECT_EQ(testing::slurp(path("b.txt")), "old b\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"b.txt"}) << "a temporary was left";
}

TEST_F(Hardening, ASignalDuringTheRenamesTakesEffectAfterTheLast) {
  write("b.txt", "old b\n");
  const int status = inChild([&] {
    OutputSet set;
    set.add(path("a.txt"), "new a\n");
    set.add(path("b.txt"), "new b\n");
    set.add(path("c.txt"), "new c\n");
    set.commit([](size_t renamed) {
      if (renamed == 1) ::raise(SIGTERM);  // after the first rename
    });
  });
  EXPECT_TRUE(diedOf(status, SIGTERM)) << status;
  EXPECT_EQ(testing::slurp(path("a.txt")), "new a\n");
  EXPECT_EQ(testing::slurp(path("b.txt")), "new b\n");
  EXPECT_EQ(testing::slurp(path("c.txt")), "new c\n");
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.txt", "b.txt", "c.txt"}));
}

TEST_F(Hardening, ASignalFromOutsideDuringTheRenamesIsDeferredToo) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    installOutputCleanupOnSignals();
    OutputSet set;
    set.add(path("x.txt"), "x\n");
    set.add(path("y.txt"), "y\n");
    set.commit([&](size_t renamed) {
      if (renamed != 1) return;
      // Hold SIGTERM until sigsuspend, so it cannot come between the write and the wait.
      sigset_t term, old;
      sigemptyset(&term);
      sigaddset(&term, SIGTERM);
      sigprocmask(SIG_BLOCK, &term, &old);
      (void)!::write(ready[1], "r", 1);
      sigdelset(&old, SIGTERM);
      sigsuspend(&old);  // returns once the handler ran (and deferred the signal)
      sigprocmask(SIG_UNBLOCK, &term, nullptr);
    });
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(diedOf(status, SIGTERM)) << status;
  EXPECT_EQ(entries(), (std::vector<std::string>{"x.txt", "y.txt"}));
}

// --- The device watchdog ---------------------------------------------------------------------

// Loops whose bounds the compiler cannot know; llvmpipe cuts each at 65 535 iterations,
// sixteen of them over 100 000 invocations still take minutes.
constexpr const char* kSpinningInclude = R"(#ifndef BRDF_SPIN
#define BRDF_SPIN
#define BRDF_SPIN_LOOP for (int i = 0; i < n0; ++i) acc = sin(acc * 1.7 + float(i));
vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0) {
  float acc = roughness;
  int n0 = 1000000000 + int(metalness * 7.0);
  BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP
  BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP BRDF_SPIN_LOOP
  return vec3(acc) * 1e-30;
}
#endif
)";

TEST_F(Hardening, AKernelThatDoesNotEndFailsAfterTheTimeout) {
  write("spin.glsl", kSpinningInclude);

  const auto start = std::chrono::steady_clock::now();
  const auto r = runCli(
      "check --preset lecture --lang glsl --precision fp32 --vectors 100000 --category random "
      "--timeout 2 --include " +
          path("spin.glsl"),
      "timeout 120");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.status == 2 && r.err.find("mesa-vulkan-drivers") != std::string::npos) GTEST_SKIP() << r.err;
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("device did not finish in 2 s"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 60) << "the watchdog did not fire";
}

// The graphics path (check --stage fragment, vulkan_graphics.cpp) waits under the same watchdog.
TEST_F(Hardening, AFragmentShaderThatDoesNotEndFailsAfterTheTimeout) {
  write("spin.glsl", kSpinningInclude);
  const auto start = std::chrono::steady_clock::now();
  const auto r = runCli(
      "check --preset lecture --lang glsl --precision fp32 --vectors 100000 --category random "
      "--stage fragment --timeout 2 --include " +
          path("spin.glsl"),
      "timeout 120");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.status == 2 && r.err.find("mesa-vulkan-drivers") != std::string::npos) GTEST_SKIP() << r.err;
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("device did not finish in 2 s"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 60) << "the watchdog did not fire";
}

}  // namespace
}  // namespace brdfgen

#include "gen/sections.h"

namespace brdfgen {
namespace {

std::string expand(std::string_view text) {
  return expandSections(
      text, [](std::string_view) { return true; }, [](std::string_view n) { return std::string(n); },
      [](std::string_view e, std::string_view) { return std::string(e); });
}

// Found by fuzz_sections: a stray close popped the last section state (undefined
// behaviour), and an unclosed {{ wrapped its position around and looped.
TEST(HardeningSections, UnbalancedTemplatesAreAnErrorNamingTheLine) {
  EXPECT_EQ(expand("{{#a}}\nx {{b}}\n{{/a}}\n"), "x b\n");
  try {
    expand("a\n{{/x}}\n");
    ADD_FAILURE() << "accepted a stray close";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("template line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(expand("x {{name\n"), UserError);
  EXPECT_THROW(expand("{{#open\n"), UserError);
}

}  // namespace
}  // namespace brdfgen
