// One reproduction per class of broken promise the audit of every command found (one reader,
// one compile-first child, one exit rule, one way out, nothing from the user pasted into
// generated code, shard integrity). Each ran against the unfixed brdfgen
// (BRDFGEN_CLI_UNDER_TEST) and failed there. Every CLI call is bounded by `timeout`, so a
// regression fails instead of hanging.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/pipeline_cache.h"
#include "cli/shard.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/scratch_dir.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;
using testing::lineCount;
using testing::runCli;
using testing::slurp;

class Guarantees : public testing::ScratchDirTest {
 protected:
  Guarantees() : ScratchDirTest("guarantees") {}
  // The lecture preset's include, with `function` defined before brdf_direct and its result
  // multiplied by `call`(NdotL), so that glslang compiles it (dead code it would not).
  std::string lectureUsing(const std::string& function, const std::string& call) const {
    const auto r = runCli("emit --preset lecture --lang glsl --precision fp32");
    EXPECT_EQ(r.status, 0) << r.err;
    std::string text = r.out;
    text.replace(text.find("vec3 brdf_direct(vec3 n"), 0, function + "\n");
    const std::string ret = "    return diffuse * albedo + spec;";
    text.replace(text.find(ret), ret.size(), "    return (diffuse * albedo + spec) * " + call + "(NdotL);");
    return text;
  }
  static void expectError(const testing::CliResult& r, const std::string& mentions) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << "expected '" << mentions << "' in: " << r.err;
  }
};

// --- One reader -------------------------------------------------------------------------------

// golden --check read each golden file with an ifstream: a FIFO among them hung it for ever.
TEST_F(Guarantees, AGoldenFileThatIsAFifoIsRefused) {
  fs::create_directories(path("golden"));
  ASSERT_EQ(::mkfifo(path("golden/lecture.glsl.fp32.glsl").c_str(), 0666), 0);
  expectError(runCli("golden --check " + path("golden"), "timeout 60"),
              "golden file " + path("golden/lecture.glsl.fp32.glsl") + " is not a regular file (a FIFO)");
}

// The pipeline caches were read with ifstreams: one FIFO in the default cache hung every plain
// `check`, and one as --pipeline-cache's index hung the run that used it.
TEST_F(Guarantees, AFifoInAPipelineCacheHangsNothing) {
  const std::string env = "XDG_CACHE_HOME=" + path("xdg") + " HOME=" + path("home") + " timeout 120";
  const std::string quick = "check --preset lecture --lang glsl --precision fp32 --vectors 0 --category roughness-zero";
  ASSERT_EQ(runCli(quick, env).status, 0);  // fills the default VkPipelineCache file
  size_t fifos = 0;
  for (const auto& e : fs::recursive_directory_iterator(path("xdg")))
    if (e.is_regular_file() && e.path().filename().string().rfind("vk-pipeline-cache-", 0) == 0) {
      const std::string file = e.path().string();
      fs::remove(file);
      ASSERT_EQ(::mkfifo(file.c_str(), 0666), 0);
      ++fifos;
    }
  ASSERT_GT(fifos, 0u) << "no default pipeline cache file was written: the reproduction needs another path";
  // The default cache is an optimisation: ignored, and the check runs.
  EXPECT_EQ(runCli(quick, env).status, 0);
  // An explicit cache directory whose index is not a regular file is bad input.
  fs::create_directories(path("cache"));
  ASSERT_EQ(::mkfifo(path("cache/brdfgen-pipelines.txt").c_str(), 0666), 0);
  expectError(runCli("check --limit 2 --lang glsl --precision fp32 --vectors 0 --category roughness-zero "
                     "--pipeline-cache " +
                         path("cache"),
                     env),
              "brdfgen-pipelines.txt is not a regular file (a FIFO)");
}

// Text is read the same way by every reader: a scene with a byte order mark and CRLF line ends
// is the same scene.
TEST_F(Guarantees, ABomAndCrlfAreReadTheSameEverywhere) {
  std::string text = slurp((fs::path(BRDFGEN_SOURCE_DIR) / "docs/examples/sun-dielectrics.toml").string());
  const std::string plain = write("plain.toml", text);
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string windows = write("windows.toml", "\xEF\xBB\xBF" + crlf);
  const auto a = runCli("emit --scene " + plain), b = runCli("emit --scene " + windows);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  auto body = [](std::string s) { return s.substr(s.find("#ifndef")); };  // the header names the file
  EXPECT_EQ(body(a.out), body(b.out));
  // And the variants list, the same way.
  const std::string list = write("variants.txt", "\xEF\xBB\xBFlecture\r\n# a comment\r\n");
  const auto c =
      runCli("compare --variants " + list + " --vectors 1 --rounds 1 --repeats 1 --out " + path("cmp"), "timeout 300");
  EXPECT_EQ(c.status, 0) << c.out << c.err;
}

// --- One compile-first child, with limits ---------------------------------------------------

// render compiled the user's include in-process only: an 80 000-term expression (valid GLSL)
// crashed glslang and brdfgen with it (exit 139), after nothing was checked.
TEST_F(Guarantees, RenderCompilesTheIncludeInTheChildFirst) {
  std::string terms = "x";
  for (int i = 1; i < 80000; ++i) terms += " + x";
  const std::string f =
      write("long.glsl", lectureUsing("float brdf_long(float x) { return " + terms + "; }", "brdf_long"));
  const auto r = runCli("render --preset lecture --include " + f + " --out " + path("pictures"), "timeout 120");
  expectError(r, f);
  EXPECT_FALSE(fs::exists(path("pictures"))) << "render wrote pictures of an include it then refused";
}

// An 18 000-deep call chain made glslang run for minutes: the child's CPU limit ends it.
TEST_F(Guarantees, ACompileThatDoesNotEndIsStoppedByTheChildsLimit) {
  std::string chain = "float brdf_c0(float x) { return x; }\n";
  for (int i = 1; i <= 18000; ++i)
    chain += "float brdf_c" + std::to_string(i) + "(float x) { return brdf_c" + std::to_string(i - 1) + "(x); }\n";
  chain += "float brdf_chain(float x) { return brdf_c18000(x); }";
  const std::string f = write("chain.glsl", lectureUsing(chain, "brdf_chain"));
  const auto t0 = std::chrono::steady_clock::now();
  const auto r =
      runCli("check --preset lecture --lang glsl --precision fp32 --vectors 0 --category roughness-zero --include " + f,
             "timeout 120");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  expectError(r, f + ": glslang did not finish compiling it");
  EXPECT_LT(s, 60) << "bounded by the child's CPU limit (cli/compile_first.h)";
}

// --- The watchdog on pipeline creation --------------------------------------------------------

// A 60 000-element constant array compiles in glslang but keeps lavapipe's compiler busy in
// vkCreateComputePipelines for minutes, where --timeout did not reach.
TEST_F(Guarantees, PipelineCreationIsUnderTheWatchdog) {
  std::string values;
  for (int i = 0; i < 60000; ++i) values += (i ? ", " : "") + std::to_string(i % 7) + ".0";
  const std::string f =
      write("array.glsl", lectureUsing("const float brdf_table[60000] = float[60000](" + values +
                                           ");\nfloat brdf_arr(float x) { return brdf_table[int(x * 59999.0)]; }",
                                       "brdf_arr"));
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = runCli(
      "check --preset lecture --lang glsl --precision fp32 --vectors 0 --category roughness-zero "
      "--timeout 3 --include " +
          f,
      "timeout 120");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, 1) << r.out << r.err;  // a device step that did not finish: a failed run
  EXPECT_NE(r.err.find("did not build kernel"), std::string::npos) << r.err;
  EXPECT_LT(s, 60);
}

// --- One exit rule ----------------------------------------------------------------------------

// A spot light of range 1e-45 folded into the specialized include made it fail most vectors
// (the unspecialized one passes), while compare --scene printed a speed-up and exited 0. The
// literal is a subnormal number, which the device flushes to 0 or not (the failures came and went
// between runs): such a scene is refused at its line, never specialized wrongly.
TEST_F(Guarantees, ASceneTheSpecializationWouldGetWrongIsRefused) {
  const std::string scene = write("spot.toml",
                                  "preset = \"lecture\"\nlang = \"glsl\"\nprecision = \"fp32\"\n[material]\n"
                                  "roughness = { min = 0.2, max = 1.0 }\n[[lights]]\ntype = \"spot\"\n"
                                  "position = [0.0, 0.0, 1.0]\ndirection = [0.0, 0.0, -1.0]\nrange = 1e-45\n"
                                  "cos_inner = 0.9\ncos_outer = 0.8\ncolor = [1.0, 1.0, 1.0]\nintensity = 1.0\n");
  expectError(runCli("compare --scene " + scene + " --vectors 200", "timeout 300"),
              scene + ":7: lights[0].range: 1.401298464324817e-45 is below the smallest normal fp32 number");
  expectError(runCli("emit --scene " + scene), scene + ":7: lights[0].range");
  // Passed at run time, the same light is the engine's business: the unspecialized include.
  EXPECT_EQ(runCli("emit --no-specialize --scene " + scene).status, 0);
}

// A command rejecting its own numbers is exit 2 before it draws: `--roughness nan` drew an
// all-NaN error map, reported "4096 inside", exit 0.
TEST_F(Guarantees, RenderRefusesNumbersThatMakeNoPicture) {
  for (const char* bad : {"--roughness nan", "--roughness -0.5", "--roughness 2", "--size -3", "--size 0",
                          "--exposure nan", "--exposure -1", "--exposure inf"}) {
    const auto r = runCli(std::string("render --preset lecture --out ") + path("pictures") + " " + bad, "timeout 60");
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.out << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << bad << "\n" << r.err;
    EXPECT_FALSE(fs::exists(path("pictures"))) << bad;
  }
}

// stdout is an output: a report that cannot be written is an error.
TEST_F(Guarantees, AFullStdoutIsExitTwo) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  const std::string cmd = "'" + testing::cliPath() + "' emit --preset lecture > /dev/full 2>" + path("err");
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2) << slurp(path("err"));
  EXPECT_NE(slurp(path("err")).find("standard output"), std::string::npos) << slurp(path("err"));
}

// --- One way out ------------------------------------------------------------------------------

// Replacing a file keeps its permissions (it was made 0644 whatever it had been).
TEST_F(Guarantees, AReplacedOutputKeepsItsMode) {
  const std::string f = write("mine.glsl", "old\n");
  ASSERT_EQ(::chmod(f.c_str(), 0640), 0);
  ASSERT_EQ(runCli("emit --preset lecture -o " + f).status, 0);
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_NE(slurp(f).find("brdf_direct("), std::string::npos);
}

// Two runs sharing a --pipeline-cache merge their index under a lock: the last writer no longer
// drops what the other saved after it loaded.
TEST_F(Guarantees, ThePipelineIndexIsMergedNotOverwritten) {
  backends::DeviceInfo device;
  device.name = "test device";
  const std::string dir = path("cache");
  {
    cli::PipelineCacheDir a(dir);
    a.load(device);
    {
      cli::PipelineCacheDir b(dir);
      b.load(device);
      b.add("glsl fp32", "key-b");
      b.save(device);
    }
    a.add("glsl fp32", "key-a");
    a.save(device);  // a loaded before b saved
  }
  cli::PipelineCacheDir c(dir);
  c.load(device);
  EXPECT_TRUE(c.has("glsl fp32", "key-a"));
  EXPECT_TRUE(c.has("glsl fp32", "key-b")) << "the later save dropped the other run's entry";
}

// --- Nothing from the user pasted into generated code ----------------------------------------

// A scene path is copied into the include's header comment: a newline in a directory name
// ended the comment, and the rest of the name became live code of the include.
TEST_F(Guarantees, AScenePathCannotBecomeCode) {
  const fs::path evil = dir_ / "a\n#define brdf_direct(n, v, l, a, r, m, f) vec3(0)\n";
  fs::create_directories(evil);
  const fs::path scene = evil / "scene.toml";
  fs::copy_file(fs::path(BRDFGEN_SOURCE_DIR) / "docs/examples/sun-dielectrics.toml", scene);
  const std::string quoted = "'" + scene.string() + "'";
  const auto r = runCli("emit --scene " + quoted + " -o " + path("out.glsl"), "timeout 60");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(slurp(path("out.glsl")));
  for (std::string line; std::getline(lines, line);)
    EXPECT_NE(line.rfind("#define brdf_direct(", 0), 0u) << "the path became code: " << line;
}

// glslang writes an include's name into a `#line` of its own: a `"` in the name broke it, and a
// valid include was refused.
TEST_F(Guarantees, AnIncludeWhoseNameHasAQuoteWorks) {
  const auto emitted = runCli("emit --preset lecture --lang glsl --precision fp32");
  ASSERT_EQ(emitted.status, 0);
  const std::string f = write("my\"brdf.glsl", emitted.out);
  const auto r = runCli(
      "check --preset lecture --lang glsl --precision fp32 --vectors 0 --category roughness-zero "
      "--include '" +
          f + "'",
      "timeout 120");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  // An error in it still names the file as given.
  const std::string bad = write("bad\"brdf.glsl", emitted.out + "\nfloat brdf_broken( {\n");
  const auto e =
      runCli("check --preset lecture --lang glsl --precision fp32 --vectors 0 --include '" + bad + "'", "timeout 120");
  expectError(e, bad + ":");
}

// A key's number beyond the format became a literal that is inf in the shader.
TEST_F(Guarantees, AKeyNumberTheFormatCannotHoldIsAnError) {
  const auto emitted = runCli("emit --preset lecture");
  const size_t at = emitted.out.find("// variant: ");
  ASSERT_NE(at, std::string::npos);
  const std::string key = emitted.out.substr(at + 12, emitted.out.find('\n', at) - at - 12);
  expectError(runCli("emit --variant " + key + ",dclamp=max:1e39"), "dclamp=max");
  expectError(runCli("emit --precision fp16 --variant " + key + ",dclamp=max:70000"), "fp16 maximum 65504");
  EXPECT_EQ(runCli("emit --precision fp16 --variant " + key + ",dclamp=max:65504").status, 0);
}

// A scene's number the include's format cannot hold was folded into an inf literal, and the
// error named an internal file (`brdf_shade.glsl:171: 'inf' : undeclared identifier`).
TEST_F(Guarantees, ASceneNumberTheFormatCannotHoldIsAnErrorAtItsLine) {
  const std::string scene = write("bright.toml",
                                  "preset = \"lecture\"\nlang = \"glsl\"\nprecision = \"fp16\"\n"
                                  "[[lights]]\ntype = \"directional\"\ndirection = [0.0, 0.0, -1.0]\n"
                                  "color = [1.0, 1.0, 1.0]\nintensity = 100000.0\n");
  expectError(runCli("emit --scene " + scene), scene + ":5: lights[0].intensity: 1e+05 is above the fp16 maximum");
  // fp32 holds it.
  EXPECT_EQ(runCli("emit --precision fp32 --scene " + scene).status, 0);
}

// --- Shard integrity --------------------------------------------------------------------------

TEST_F(Guarantees, MergeRefusesAShardWhoseResultsWereEdited) {
  const std::string base = "compile --limit 4 --lang glsl --precision fp32";
  ASSERT_EQ(runCli(base + " --shard 0/2 --json " + path("s0.json")).status, 0);
  ASSERT_EQ(runCli(base + " --shard 1/2 --json " + path("s1.json")).status, 0);
  const std::string merge = "merge " + path("s0.json") + " " + path("s1.json") + " -o " + path("all.json");
  ASSERT_EQ(runCli(merge).status, 0);
  fs::remove(path("all.json"));
  const nlohmann::json good = nlohmann::json::parse(slurp(path("s1.json")));

  // A result that says pass with 50 failing vectors (docs/ci.md: refused), digest left as it was.
  nlohmann::json edited = good;
  edited["results"][0]["fail"] = 50;
  std::ofstream(path("s1.json")) << edited.dump();
  expectError(runCli(merge), "results_digest");
  // The same with the digest recomputed: the statuses disagree with the counts.
  cli::sealResults(edited);
  std::ofstream(path("s1.json")) << edited.dump();
  expectError(runCli(merge), "says pass with 50 failing vectors");
  // A totals line that disagrees with the results.
  edited = good;
  edited["failed"] = 1;
  std::ofstream(path("s1.json")) << edited.dump();
  expectError(runCli(merge), "failed");
  EXPECT_FALSE(fs::exists(path("all.json")));
}

}  // namespace
}  // namespace brdfgen
