// The include front end, as a user meets it: `check/properties --include FILE -I DIR`.
// Reading (empty, not a regular file, too large), nested includes (only inside -I, bounded,
// no cycles), #version, located errors (FILE:LINE, the entry point by its signature), the
// kernel ABI (no resource of its own), HLSL precision (min16float in fp32 is 32-bit), and
// the exit codes (3 when nothing ran). Each bad input: one line on stderr, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "conformance/backends/opengl/backend.h"
#include "conformance/backends/select.h"
#include "conformance/kernel/kernel.h"
#include "conformance/tests/cli_runner.h"
#include "gen/emitter.h"
#include "gen/include_file.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;
using testing::lineCount;
using testing::runCli;

class IncludeFrontEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("brdfgen-inc-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  static std::string lecture(Language lang = Language::glsl, Precision p = Precision::fp32) {
    return emitInclude(presetKey("lecture"), {lang, p, "lecture"}).text;
  }
  static std::string preset(const std::string& name, Language lang, Precision p) {
    return emitInclude(presetKey(name), {lang, p, name}).text;
  }
  // The 1-based line of the first occurrence of `what` in `text`.
  static int lineOf(const std::string& text, const std::string& what) {
    const size_t at = text.find(what);
    EXPECT_NE(at, std::string::npos) << what;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }
  // check on a few vectors: a user error must come before any device work.
  static std::string check(const std::string& file, const std::string& more = "") {
    return "check --preset lecture --lang glsl --precision fp32 --vectors 64 --category random --include '" + file +
           "' " + more;
  }
  static void expectError(const testing::CliResult& r, const std::string& mentions) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << "expected '" << mentions << "' in: " << r.err;
  }
  fs::path dir_;
};

// --- A: reading the include ---------------------------------------------------------

// An empty include used to fall back to the generated one and PASS (a false pass).
TEST_F(IncludeFrontEnd, EmptyOrBlankIncludeIsAnError) {
  for (const char* text : {"", "  \n\t\n\r\n"}) {
    const std::string f = write("empty.glsl", text);
    expectError(runCli(check(f)), f + " is empty");
    expectError(runCli("properties --preset lecture --lang glsl --precision fp32 --include " + f), f + " is empty");
  }
}

TEST_F(IncludeFrontEnd, OnlyRegularFilesAreRead) {
  // A directory used to be "internal error: basic_filebuf::underflow"; /dev/zero read for ever.
  expectError(runCli(check(dir_.string())), "is a directory");
  expectError(runCli(check("/dev/zero"), "timeout 60"), "/dev/zero is not a regular file");
  expectError(runCli(check((dir_ / "missing.glsl").string())), "No such file or directory");
}

TEST_F(IncludeFrontEnd, SizeIsCappedAtOneMiB) {
  const std::string f = write("big.glsl", lecture() + std::string(kMaxIncludeBytes, ' '));
  expectError(runCli(check(f)), "larger than 1 MiB");
  EXPECT_THROW(readIncludeFile(f), UserError);
  const std::string nul = write("nul.glsl", "// a\n// b\n" + std::string(1, '\0'));
  expectError(runCli(check(nul)), nul + ":3: not text");
}

// An include that includes itself used to recurse inside glslang without end.
TEST_F(IncludeFrontEnd, SelfIncludeIsALocatedError) {
  const std::string text = "// BRDF\n#include \"self.glsl\"\n" + lecture();
  const std::string f = write("self.glsl", text);
  const auto r = runCli(check(f, "-I " + dir_.string()), "timeout 60");
  expectError(r, f + ":2:");
  EXPECT_NE(r.err.find("includes itself"), std::string::npos) << r.err;
  // The reported spelling: the hidden kernel's include name is not reachable from the user's file.
  const std::string g = write("brdf_direct.glsl", "#include \"brdf_direct.glsl\"\n" + lecture());
  expectError(runCli(check(g, "-I " + dir_.string()), "timeout 60"), g + ":1:");
  expectError(runCli(check(g), "timeout 60"), "no -I directory given");
  // Through another file: a.glsl -> b.glsl -> a.glsl.
  const std::string a = write("a.glsl", "#include \"b.glsl\"\n" + lecture());
  write("b.glsl", "\n\n#include \"a.glsl\"\n");
  const auto ra = runCli(check(a, "-I " + dir_.string()), "timeout 60");
  expectError(ra, "b.glsl:3:");
  EXPECT_NE(ra.err.find("includes itself through another file"), std::string::npos) << ra.err;
}

TEST_F(IncludeFrontEnd, NestingIsBounded) {
  // Seventeen distinct files, each including the next: deeper than kMaxIncludeDepth.
  for (int i = 0; i <= kMaxIncludeDepth + 1; ++i)
    write("d" + std::to_string(i) + ".glsl", "#include \"d" + std::to_string(i + 1) + ".glsl\"\n");
  const std::string top = write("top.glsl", "#include \"d0.glsl\"\n" + lecture());
  const auto r = runCli(check(top, "-I " + dir_.string()));
  expectError(r, "nested more than 16 deep");
}

// --- B: ergonomics ------------------------------------------------------------------

TEST_F(IncludeFrontEnd, NestedIncludesResolveInsideTheIncludeDirectories) {
  write("lib/lecture_body.glsl", lecture());
  const std::string f = write("mine.glsl", "// my BRDF\n#include \"lecture_body.glsl\"\n");
  const auto ok = runCli(check(f, "-I " + (dir_ / "lib").string()));
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("PASS"), std::string::npos) << ok.out;
  // the same through the OpenGL backend, where the include is pasted (nested ones expanded)
  const auto gl = runCli(check(f, "-I " + (dir_ / "lib").string() + " --backend opengl"));
  EXPECT_EQ(gl.status, 0) << gl.out << gl.err;
  // without -I, outside it, absolute
  expectError(runCli(check(f)), f + ":2: #include \"lecture_body.glsl\": no -I directory given");
  const std::string up = write("lib/up.glsl", "#include \"../lib/../mine.glsl\"\n");
  expectError(runCli(check(up, "-I " + (dir_ / "lib").string())), "resolves outside -I");
  const std::string abs = write("abs.glsl", "#include \"" + (dir_ / "lib/lecture_body.glsl").string() + "\"\n");
  expectError(runCli(check(abs, "-I " + (dir_ / "lib").string())), "an absolute path");
  expectError(runCli(check(f, "-I " + (dir_ / "nope").string())), "not a directory");
  expectError(runCli("check --preset lecture --lang glsl --precision fp32 -I " + dir_.string()),
              "-I DIR goes with --include FILE");
}

TEST_F(IncludeFrontEnd, VersionLineIsStrippedWithANote) {
  const std::string f = write("versioned.glsl", "#version 450\n" + lecture());
  const auto r = runCli(check(f));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.err.find(f + ":1: note: #version line ignored"), std::string::npos) << r.err;
  std::string t = "a\n  #  version 310 es\r\nb\n#versionX\n";
  EXPECT_EQ(stripVersionLines(t), std::vector<int>{2});
  EXPECT_EQ(t, "a\n\r\nb\n#versionX\n");
}

TEST_F(IncludeFrontEnd, CompileErrorsNameTheUsersFileAndLine) {
  std::string text = lecture();
  const std::string from = "real3 h = normalize(v + l);";
  const std::string glslFrom = "vec3 h = normalize(v + l);";
  ASSERT_NE(text.find(glslFrom), std::string::npos) << from;
  text.replace(text.find(glslFrom), glslFrom.size(), "vec3 h = normalize(v + l) * undeclared_k;");
  const std::string f = write("typo.glsl", "// my BRDF\n" + text);
  const int line = lineOf("// my BRDF\n" + text, "undeclared_k");
  const auto r = runCli(check(f));
  expectError(r, f + ":" + std::to_string(line) + ": ");
  EXPECT_NE(r.err.find("undeclared_k"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("brdf_direct.glsl"), std::string::npos) << r.err;
  // properties takes the same path
  expectError(runCli("properties --preset lecture --lang glsl --precision fp32 --include " + f),
              f + ":" + std::to_string(line) + ": ");
  // HLSL too
  std::string h = lecture(Language::hlsl);
  h.replace(h.find("float3 h = normalize(v + l);"), 28, "float3 h = normalize(v + l) * undeclared_k;");
  const std::string fh = write("typo.hlsl", h);
  expectError(runCli("check --preset lecture --lang hlsl --precision fp32 --vectors 64 --include " + fh),
              fh + ":" + std::to_string(lineOf(h, "undeclared_k")) + ": ");
}

TEST_F(IncludeFrontEnd, MissingEntryPointNamesItsSignature) {
  struct Case {
    Language lang;
    Precision p;
    const char* signature;
  } cases[] = {
      {Language::glsl, Precision::fp32,
       "vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)"},
      {Language::hlsl, Precision::fp32,
       "float3 brdf_direct(float3 n, float3 v, float3 l, float3 albedo, float roughness, float metalness, float3 f0)"},
      {Language::glsl, Precision::fp16,
       "f16vec3 brdf_direct(f16vec3 n, f16vec3 v, f16vec3 l, f16vec3 albedo, float16_t roughness, float16_t "
       "metalness, f16vec3 f0)"},
      {Language::hlsl, Precision::fp16,
       "half3 brdf_direct(half3 n, half3 v, half3 l, half3 albedo, half roughness, half metalness, half3 f0)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(name(c.lang)) + " " + std::string(name(c.p)));
    std::string text = lecture(c.lang, c.p);
    const size_t at = text.rfind(" brdf_direct(");  // the definition (the header comment has one too)
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 13, " brdf_drect(");  // misspelled
    const std::string f = write(std::string("misspelled.") + std::string(name(c.lang)), text);
    // compiled up front: the error comes even where the run would be skipped
    const auto r = runCli("check --preset lecture --lang " + std::string(name(c.lang)) + " --precision " +
                          std::string(name(c.p)) + " --vectors 64 --include " + f);
    expectError(r, f + " defines no " + c.signature);
    EXPECT_EQ(r.err.find("check kernel:"), std::string::npos) << r.err;
    EXPECT_EQ(conformance::entryPointSignature(c.lang, c.p), c.signature);
  }
}

// The GL driver's errors name the user's file and line through #line directives.
TEST_F(IncludeFrontEnd, OpenGlErrorsMapBackThroughLineDirectives) {
  std::unique_ptr<backends::Backend> gl;
  try {
    gl = backends::openBackend("opengl", "");
  } catch (const UserError& e) {
    GTEST_SKIP() << e.what();
  }
  // The kernel the GL backend gets: the include between #line directives.
  const conformance::IncludeOrigin origin{"mine.glsl", {}};
  auto k = conformance::buildCheckKernel(lecture(), Language::glsl, Precision::fp32, conformance::Api::opengl,
                                         "lecture", &origin);
  EXPECT_NE(k.glsl.find("#line 10000001 1\n"), std::string::npos);
  ASSERT_EQ(k.sourceNames.size(), 2u);
  EXPECT_EQ(k.sourceNames[1], "mine.glsl");
  EXPECT_NO_THROW(gl->load(k));
  // An error on the include's third line, put straight into the GL text (past glslang, as
  // an error only the GL driver finds would be).
  const std::string bad = "// one\n// two\nfloat brdf_x = undeclared_gl;\n" + lecture();
  const std::string first = "#line 10000001 1\n";
  k.glsl.replace(k.glsl.find(first), first.size(), first + bad.substr(0, bad.find(lecture())));
  try {
    gl->load(k);
    FAIL() << "expected a compile error";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("mine.glsl:3: "), std::string::npos) << e.what();
  }
}

// --- C: the kernel ABI --------------------------------------------------------------

TEST_F(IncludeFrontEnd, DeclaredResourcesAreRejectedWithTheirLine) {
  struct Case {
    const char* what;
    const char* decl;   // inserted after the include guard
    const char* use;    // replaces "return " of brdf_direct's last statement
    const char* error;  // expected in the message
  } cases[] = {
      // the reported example: compiled and ran, reading whatever memory is there
      {"uniform block", "layout(set = 0, binding = 2) uniform BrdfExtra { float k; } extra;\n", "extra.k * ",
       "declares a buffer or uniform block 'extra'"},
      {"storage buffer", "layout(std430, binding = 3) buffer Scratch { float s[]; } scratch;\n", "scratch.s[0] * ",
       "declares a buffer or uniform block 'scratch'"},
      {"push constant", "layout(push_constant) uniform MorePush { float k; } more;\n", "more.k * ", "push constant"},
      {"sampler", "layout(binding = 4) uniform sampler2D brdf_lut;\n", "textureLod(brdf_lut, vec2(0.5), 0.0).r * ",
       "declares a uniform (sampler, image or texture) 'brdf_lut'"},
      {"shared memory", "shared float brdf_scratch[64];\n", "brdf_scratch[0] * ", "shared (workgroup) memory"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    std::string text = lecture();
    const std::string guard = "#define BRDF_DIRECT_INCLUDED\n";
    text.insert(text.find(guard) + guard.size(), c.decl);
    const size_t ret = text.rfind("return ");
    text.insert(ret + 7, c.use);
    const std::string f = write("abi.glsl", text);
    const auto r = runCli(check(f));
    expectError(r, f + ":" + std::to_string(lineOf(text, c.decl)) + ": ");
    EXPECT_NE(r.err.find(c.error), std::string::npos) << r.err;
  }
  // in a nested include: located there
  write("lib/extra.glsl", "// extra\nlayout(set = 0, binding = 2) uniform BrdfExtra { float k; } extra;\n");
  std::string nested = lecture();
  nested.insert(nested.rfind("return ") + 7, "extra.k * ");
  const std::string fn = write("nested.glsl", "#include \"extra.glsl\"\n" + nested);
  expectError(runCli(check(fn, "-I " + (dir_ / "lib").string())),
              (dir_ / "lib" / "extra.glsl").string() + ":2: the include declares a buffer or uniform block 'extra'");
  // main() of its own, and in HLSL a non-static global (a uniform in $Global) or an entry point
  std::string withMain = lecture() + "\nvoid main() {}\n";
  const std::string fm = write("main.glsl", withMain);
  expectError(runCli(check(fm)),
              fm + ":" + std::to_string(lineOf(withMain, "void main")) + ": the include defines main()");
  std::string h = lecture(Language::hlsl);
  const std::string hguard = "#define BRDF_DIRECT_INCLUDED\n";
  h.insert(h.find(hguard) + hguard.size(), "float brdf_gain;\n");
  h.insert(h.rfind("return ") + 7, "brdf_gain * ");
  const std::string fh = write("global.hlsl", h);
  const auto rh = runCli("check --preset lecture --lang hlsl --precision fp32 --vectors 64 --include " + fh);
  expectError(rh, fh + ":" + std::to_string(lineOf(h, "float brdf_gain;")) + ": ");
  EXPECT_NE(rh.err.find("make it static const"), std::string::npos) << rh.err;
  std::string ep = lecture(Language::hlsl) + "\n[numthreads(1, 1, 1)]\nvoid brdf_cs() {}\n";
  const std::string fe = write("ep.hlsl", ep);
  expectError(runCli("check --preset lecture --lang hlsl --precision fp32 --vectors 64 --include " + fe),
              fe + ":" + std::to_string(lineOf(ep, "[numthreads")) + ": the include declares an entry point");
}

// Every generated include holds to the ABI (the check runs on all of them).
TEST_F(IncludeFrontEnd, GeneratedIncludesPassTheAbiCheck) {
  for (const auto& pr : presets())
    for (Language lang : {Language::glsl, Language::hlsl})
      for (Precision prec : {Precision::fp32, Precision::fp16}) {
        const std::string p(pr.name);
        SCOPED_TRACE(p + " " + std::string(name(lang)) + " " + std::string(name(prec)));
        const conformance::IncludeOrigin origin{p + ".inc", {}};
        EXPECT_NO_THROW(
            conformance::buildCheckKernel(preset(p, lang, prec), lang, prec, conformance::Api::vulkan, p, &origin));
      }
}

// --- D: HLSL precision --------------------------------------------------------------

// DXC without -enable-16bit-types compiles min16float as a 32-bit float with relaxed
// precision; an fp32 check must too (it failed 67 % of vectors with 16-bit types on).
TEST_F(IncludeFrontEnd, Min16floatInFp32HlslIsThirtyTwoBit) {
  std::string text = preset("filament", Language::hlsl, Precision::fp32);
  const std::string from = "    float NdotV = max(dot(n, v), 1e-4);";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "    min16float NdotV = max(dot(n, v), 1e-4);");
  const std::string f = write("filament_min16.hlsl", text);
  const auto r = runCli("check --preset filament --lang hlsl --precision fp32 --vectors 20000 --include " + f);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
}

// glslang's HLSL types dot() of half3 as float: assigning it where half is needed fails;
// the message says why and how to write it.
TEST_F(IncludeFrontEnd, HlslHalfIntrinsicTypingIsExplained) {
  const std::string text =
      "half3 brdf_helper(half3 x) { return x; }\n"
      "half3 brdf_direct(half3 n, half3 v, half3 l, half3 albedo, half roughness, half metalness, half3 f0)\n"
      "{\n"
      "    return brdf_helper(lerp(albedo, f0, metalness) * saturate(dot(n, l)));\n"
      "}\n";
  const std::string f = write("half.hlsl", text);
  const auto r = runCli("check --preset lecture --lang hlsl --precision fp16 --vectors 64 --include " + f);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  // Debian 12's glslang (12.0) has the gap (docs/backends.md); a newer one may not.
  EXPECT_NE(r.err.find("glslang's HLSL front end returns float"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(f + ":4: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(half)dot(a, b)"), std::string::npos) << r.err;
}

// --- E: exit codes ------------------------------------------------------------------

// A CI job written this way used to pass a constant BRDF: every run skipped, exit 0.
TEST_F(IncludeFrontEnd, EverythingSkippedIsExitThree) {
  const std::string constant =
      write("constant.glsl",
            "vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)"
            " { return vec3(0.1); }\n");
  // fp16 version of the same, so that the up-front compile passes
  const std::string constant16 =
      write("constant16.glsl",
            "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n"
            "f16vec3 brdf_direct(f16vec3 n, f16vec3 v, f16vec3 l, f16vec3 albedo, float16_t roughness, float16_t "
            "metalness, f16vec3 f0) { return f16vec3(0.1hf); }\n");
  const auto r = runCli("check --include " + constant16 +
                        " --preset lecture --lang glsl --precision fp16 --backend opengl --vectors 64");
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("nothing ran"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("opengl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fp16"), std::string::npos) << r.err;
  const auto allowed = runCli("check --include " + constant16 +
                              " --preset lecture --lang glsl --precision fp16 --backend opengl --allow-skip");
  EXPECT_EQ(allowed.status, 0) << allowed.out << allowed.err;
  const auto plain = runCli("check --preset lecture --lang hlsl --precision fp32 --backend opengl --vectors 64");
  EXPECT_EQ(plain.status, 3) << plain.out << plain.err;
  const auto props = runCli("properties --preset lecture --lang hlsl --precision fp32 --backend opengl");
  EXPECT_EQ(props.status, 3) << props.out << props.err;
  // ... and the constant BRDF, when it does run, fails
  const auto ran = runCli(check(constant));
  EXPECT_EQ(ran.status, 1) << ran.out << ran.err;
  // some ran, some skipped: the ones that ran decide
  const auto mixed = runCli("check --preset lecture --lang glsl --precision all --backend opengl --vectors 64");
  EXPECT_EQ(mixed.status, 0) << mixed.out << mixed.err;
  EXPECT_NE(mixed.out.find("skipped"), std::string::npos) << mixed.out;
}

TEST_F(IncludeFrontEnd, HelpDocumentsTheExitCodes) {
  for (const char* cmd : {"check", "properties"}) {
    const auto r = runCli(std::string(cmd) + " --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("Exit status: 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("3 nothing ran"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--allow-skip"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("-I"), std::string::npos) << r.out;
  }
  for (const char* cmd : {"emit", "compile", "compare"}) {
    const auto r = runCli(std::string(cmd) + " --help");
    EXPECT_NE(r.out.find("Exit status: 0"), std::string::npos) << cmd << "\n" << r.out;
  }
}

}  // namespace
}  // namespace brdfgen

#include "conformance/compare/timing_kernel.h"
#include "gen/compiler.h"

namespace brdfgen {
namespace {

// The HLSL kernels declared `[[vk::push_constant]] BrdfPush brdf_push;`, which glslang 12
// does not take as a push constant: brdf_push became a member of the `$Global` uniform
// block at set 0, binding 0 (aliasing the input buffer), so `count` was the bits of the
// first input float. `ConstantBuffer<BrdfPush>` is a push constant block.
TEST(KernelAbi, HlslKernelsHaveARealPushConstantBlock) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    const std::string inc = emitInclude(presetKey("lecture"), {Language::hlsl, p, "lecture"}).text;
    for (const auto& words :
         {conformance::buildCheckKernel(inc, Language::hlsl, p, conformance::Api::vulkan, "lecture").spirv,
          compare::buildTimingKernel(inc, Language::hlsl, p, "lecture").spirv}) {
      const ModuleInterface m = moduleInterface(words);
      int push = 0;
      for (const auto& v : m.variables) {
        push += v.storageClass == "PushConstant";
        EXPECT_NE(v.name.rfind("$Global", 0), 0u) << "the kernel itself has a $Global uniform";
      }
      EXPECT_EQ(push, 1) << name(p);
      ASSERT_EQ(m.entryPoints.size(), 1u);
    }
  }
}

}  // namespace
}  // namespace brdfgen

namespace brdfgen {
namespace {
// The include fuzzer's glslang crash (fuzz/known-crashes/): brdfgen compiles a user's include
// in a child process first, so the crash is one located line and exit 2, not a SIGSEGV. The
// line is the malformed parameter list (line 11), a declaration: the hint is about its syntax.
TEST(IncludeFrontEndCrash, AGlslangCrashIsALocatedErrorNotACrash) {
  const std::string file =
      std::string(BRDFGEN_SOURCE_DIR) + "/fuzz/known-crashes/glslang-hlsl-acceptParameterDeclaration.hlsl";
  const auto r =
      testing::runCli("check --include " + file + " --preset lecture --lang hlsl --precision fp32 --vectors 10");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("glslang-hlsl-acceptParameterDeclaration.hlsl:11: glslang crashed compiling this line"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("check the declaration syntax"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}
}  // namespace
}  // namespace brdfgen
