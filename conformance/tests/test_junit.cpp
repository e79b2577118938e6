// JUnit XML (`--junit FILE` of check, check --limit, properties, compile; conformance/report/junit.h):
// the documents validate against conformance/tests/junit.xsd (xmllint, libxml2-utils), their
// counts match their cases, failures carry the failing vectors in hex-float, skips say why,
// and an unwritable path is a one-line error that writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "conformance/report/junit.h"
#include "conformance/tests/cli_runner.h"
#include "gen/emitter.h"
#include "gen/io.h"
#include "model/presets.h"
#include "model/variant_key.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;
using testing::runCli;
using testing::slurp;

const std::string kSchema = std::string(BRDFGEN_SOURCE_DIR) + "/conformance/tests/junit.xsd";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("brdfgen_junit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// xmllint's verdict on the file: "" when it validates, else its messages.
std::string schemaErrors(const fs::path& file) {
  const fs::path log = file.string() + ".xmllint";
  const std::string cmd =
      "xmllint --noout --schema '" + kSchema + "' '" + file.string() + "' >'" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string out = slurp(log.string());
  fs::remove(log);
  if (rc == 0) return "";
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0)
    return "xmllint is missing: apt-get install libxml2-utils (bash .ci/setup)";
  return out.empty() ? "xmllint failed" : out;
}

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Each <testsuite>'s tests/failures/errors/skipped attributes against its own cases, and the
// root's against the sum. Returns "" or what is off.
std::string countsMismatch(const std::string& xml) {
  const std::regex suite(
      R"re(<testsuite name="[^"]*" id="\d+" package="[^"]*" tests="(\d+)" failures="(\d+)" errors="(\d+)" skipped="(\d+)")re");
  const std::regex root(
      R"re(<testsuites name="[^"]*" tests="(\d+)" failures="(\d+)" errors="(\d+)" skipped="(\d+)")re");
  size_t total[4] = {};
  size_t suites = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), suite); it != std::sregex_iterator(); ++it) {
    ++suites;
    const size_t begin = it->position(), end = xml.find("</testsuite>", begin);
    const std::string body = xml.substr(begin, end - begin);
    const size_t got[4] = {countOf(body, "<testcase "), countOf(body, "<failure "), countOf(body, "<error "),
                           countOf(body, "<skipped ")};
    for (int i = 0; i < 4; ++i) {
      if (std::stoul((*it)[i + 1]) != got[i])
        return "suite " + std::to_string(suites) + ": count " + std::to_string(i) + " says " + (*it)[i + 1].str() +
               ", has " + std::to_string(got[i]);
      total[i] += got[i];
    }
  }
  if (suites != countOf(xml, "<testsuite ")) return "a <testsuite> the pattern did not read";
  std::smatch m;
  if (!std::regex_search(xml, m, root)) return "no <testsuites> root with counts";
  for (int i = 0; i < 4; ++i)
    if (std::stoul(m[i + 1]) != total[i]) return "root count " + std::to_string(i) + " is off";
  return "";
}

conformance::CheckResult syntheticResult() {
  conformance::CheckResult r;
  r.label = "lecture";
  r.key = "example-key";
  r.lang = "glsl";
  r.precision = "fp32";
  r.device.name = "llvmpipe <test & \"device\">";
  r.device.backend = "vulkan";
  r.wallSeconds = 1.25;
  conformance::CategoryTally grazing, random;
  grazing.category = "grazing", grazing.vectors = 100, grazing.pass = 97, grazing.warn = 0, grazing.fail = 3;
  random.category = "random", random.vectors = 1000, random.pass = 990, random.warn = 10, random.fail = 0;
  r.categories = {grazing, random};
  conformance::Failure f;
  f.category = "grazing";
  f.index = 7;
  f.input.n[2] = 1.0f;
  f.input.roughness = 0.5f;
  f.judgement.device = {0.75, 0.1, 0.1};
  f.judgement.lo = {0.25, 0.0, 0.0};
  f.judgement.hi = {0.5, 1.0, 1.0};
  r.failures = {f};
  r.total.fail = 3;
  return r;
}

TEST(Junit, SyntheticReportValidatesAndCountsMatch) {
  conformance::junit::Report report("check");
  report.addCheck(syntheticResult(), "vulkan");
  vectors::Selection sel = vectors::defaultSelection();
  conformance::VariantUnderTest lecture;
  lecture.key = presetKey("lecture");
  lecture.label = "lecture";
  lecture.precision = Precision::fp16;
  report.addSkippedCheck(lecture, "vulkan", sel, "llvmpipe has no 16-bit arithmetic (shaderFloat16)");
  const std::string xml = report.xml();
  const fs::path file = scratch("synthetic.xml");
  writeFileAtomically(file.string(), xml);
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  // One suite per preset x target, one case per category.
  EXPECT_EQ(countOf(xml, "<testsuite "), 2u);
  EXPECT_EQ(countOf(xml, "<testcase "), 2 + sel.categories.size());
  EXPECT_NE(xml.find("<testsuite name=\"lecture [glsl, fp32, vulkan]\""), std::string::npos);
  EXPECT_NE(xml.find("classname=\"brdfgen.check.lecture.glsl.fp32.vulkan\" name=\"grazing\""), std::string::npos);
  // The failure: its count in the message, the vector in hex-float in the body.
  EXPECT_NE(xml.find("message=\"3 of 100 vectors outside the tolerance"), std::string::npos) << xml;
  EXPECT_NE(xml.find("FAIL grazing[7]"), std::string::npos);
  EXPECT_NE(xml.find("device 0x1.8p-1"), std::string::npos) << xml;  // 0.75 in hex-float
  EXPECT_NE(xml.find("roughness = 0x1p-1"), std::string::npos);
  // Warnings are notes on a passing case, not failures.
  EXPECT_NE(xml.find("10 of 1000 vectors passed with a warning"), std::string::npos);
  // The skip says why, once per category.
  EXPECT_EQ(countOf(xml, "<skipped message=\"llvmpipe has no 16-bit arithmetic (shaderFloat16)\"/>"),
            sel.categories.size());
  // Escaped, so it parses (the schema check above), and reads back as written.
  EXPECT_NE(xml.find("llvmpipe &lt;test &amp; &quot;device&quot;&gt;"), std::string::npos);
}

TEST(Junit, SweepAndCompileHaveACasePerKeyWithTheirFailures) {
  const std::vector<VariantKey> keys = {validKeyAt(0), validKeyAt(1), validKeyAt(2)};
  conformance::SweepRequest req;
  req.keys = {keys[0], keys[1], keys[2]};
  req.targets = {{Language::glsl, Precision::fp32}, {Language::hlsl, Precision::fp32}};
  conformance::SweepResult r;
  r.checks = 6;
  r.seconds = 2;
  conformance::CheckResult failing = syntheticResult();
  r.failures = {{keys[1], {Language::glsl, Precision::fp32}, "", failing},
                {keys[2], {Language::hlsl, Precision::fp32}, "kernel did not compile: 'x' : undeclared", {}}};
  conformance::junit::Report report("check");
  report.addSweep(req, r, "vulkan", "llvmpipe");
  report.addSkippedSweepTarget(req, {Language::glsl, Precision::fp16}, "vulkan", "no shaderFloat16");
  std::string xml = report.xml();
  fs::path file = scratch("sweep.xml");
  writeFileAtomically(file.string(), xml);
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  EXPECT_EQ(countOf(xml, "<testsuite "), 3u);
  EXPECT_EQ(countOf(xml, "<testcase "), 9u);
  EXPECT_EQ(countOf(xml, "<failure "), 1u);
  EXPECT_EQ(countOf(xml, "<error "), 1u);
  EXPECT_EQ(countOf(xml, "<skipped message=\"no shaderFloat16\"/>"), 3u);
  // The failure is on keys[1] in the glsl suite, named by its categories, with its vectors.
  const size_t at =
      xml.find("name=\"" + keys[1].str() + "\">\n      <failure message=\"outside the tolerance: grazing (3 of 100)\"");
  EXPECT_NE(at, std::string::npos) << xml;
  EXPECT_LT(at, xml.find("[hlsl, fp32, vulkan]"));
  EXPECT_NE(xml.find("<error message=\"kernel did not compile: &apos;x&apos; : undeclared\" type=\"could-not-run\">"),
            std::string::npos)
      << xml;

  conformance::CompileSummary s;
  s.failures = {{keys[0], {Language::hlsl, Precision::fp16}, "ERROR: 0:12: 'half' : undeclared"}};
  conformance::junit::Report compile("compile");
  compile.addCompile(req.keys, conformance::allTargets(), s);
  xml = compile.xml();
  file = scratch("compile.xml");
  writeFileAtomically(file.string(), xml);
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  EXPECT_EQ(countOf(xml, "<testcase "), 12u);
  EXPECT_EQ(countOf(xml, "<failure "), 1u);
  EXPECT_NE(xml.find("compile-keys [hlsl, fp16, glslang+spirv-val]"), std::string::npos) << xml;
}

TEST(Junit, EscapesMarkupAndControlCharacters) {
  EXPECT_EQ(conformance::junit::escape("a<b>&\"c'\x01"), "a&lt;b&gt;&amp;&quot;c&apos;?");
  EXPECT_EQ(conformance::junit::escape("1\n2"), "1&#10;2");
  EXPECT_EQ(conformance::junit::escape("1\n2", false), "1\n2");
}

TEST(Junit, SchemaRejectsASkipWithoutItsReason) {
  // The schema can fail: a skip with no message, and counts missing, do not validate.
  const fs::path file = scratch("bad.xml");
  writeFileAtomically(file.string(),
                      "<?xml version=\"1.0\"?>\n<testsuites tests=\"1\" failures=\"0\" errors=\"0\" skipped=\"1\" "
                      "time=\"0\"><testsuite name=\"s\" tests=\"1\" failures=\"0\" errors=\"0\" skipped=\"1\" "
                      "time=\"0\" timestamp=\"2026-01-01T00:00:00\" hostname=\"h\"><testcase classname=\"c\" "
                      "name=\"n\"><skipped/></testcase></testsuite></testsuites>\n");
  const std::string errors = schemaErrors(file);
  ASSERT_EQ(errors.find("xmllint is missing"), std::string::npos) << errors;
  EXPECT_NE(errors, "");
}

// The CLI, on lavapipe: a passing check, a failing include, skips, --limit, properties, compile.
class JunitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto r = runCli("devices");
    if (r.out.find("vulkan") == std::string::npos) GTEST_SKIP() << "no Vulkan device: " << r.out << r.err;
  }
};

TEST_F(JunitCli, CheckPassingAndFailingInclude) {
  const fs::path file = scratch("check.xml");
  auto r = runCli("check --preset lecture --lang glsl --precision fp32 --vectors 2000 --junit " + file.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  std::string xml = slurp(file.string());
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  EXPECT_EQ(countOf(xml, "<testsuite "), 1u);
  EXPECT_EQ(countOf(xml, "<testcase "), vectors::defaultSelection().categories.size());
  EXPECT_EQ(countOf(xml, "<failure "), 0u);
  EXPECT_NE(xml.find("<property name=\"key\" value=\"" + presetKey("lecture").str() + "\"/>"), std::string::npos);

  // A mistaken include fails; its failing cases carry hex-float vectors; exit 1, file written.
  std::string inc = emitInclude(presetKey("lecture"), {Language::glsl, Precision::fp32, "lecture"}).text;
  const std::string from = "(1.0 - metalness)";
  ASSERT_NE(inc.find(from), std::string::npos);
  inc.replace(inc.find(from), from.size(), "(1.0 + metalness)");
  const fs::path broken = scratch("broken.glsl");
  writeFileAtomically(broken.string(), inc);
  r = runCli("check --include " + broken.string() +
             " --preset lecture --lang glsl --precision fp32 --vectors 2000 "
             "--junit " +
             file.string());
  ASSERT_EQ(r.status, 1) << r.out << r.err;
  xml = slurp(file.string());
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  EXPECT_GE(countOf(xml, "<failure "), 1u) << xml;
  EXPECT_TRUE(std::regex_search(xml, std::regex(R"(device -?0x[0-9a-f.]+p[-+]\d+)"))) << xml;
}

TEST_F(JunitCli, SkippedPathsAcrossBackends) {
  // fp16 on --backend all: the GL path runs fp32 only, so it is a skip with that reason.
  const fs::path file = scratch("all.xml");
  const auto r = runCli(
      "check --backend all --preset lecture --precision fp16 --category grazing --vectors 0 "
      "--junit " +
      file.string());
  ASSERT_LE(r.status, 1) << r.out << r.err;
  const std::string xml = slurp(file.string());
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  // The GL suite: every case skipped, with the reason (fp32 only, or the backend's own when
  // there is no GL driver here).
  const size_t gl = xml.find("<testsuite name=\"lecture [glsl, fp16, opengl]\"");
  ASSERT_NE(gl, std::string::npos) << xml;
  const std::string body = xml.substr(gl, xml.find("</testsuite>", gl) - gl);
  EXPECT_GE(countOf(body, "<testcase "), 1u);
  EXPECT_EQ(countOf(body, "<skipped message=\""), countOf(body, "<testcase ")) << body;
  EXPECT_NE(body.find(" skipped=\"1\""), std::string::npos) << body;
  EXPECT_NE(xml.find("<testsuite name=\"lecture [hlsl, fp16, vulkan]\""), std::string::npos) << xml;
}

TEST_F(JunitCli, LimitHasACasePerKeyPerTarget) {
  const fs::path file = scratch("limit.xml");
  const auto r = runCli("check --limit 2 --lang glsl --category grazing --vectors 0 --junit " + file.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string xml = slurp(file.string());
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  EXPECT_EQ(countOf(xml, "<testsuite "), 2u) << xml;  // glsl fp32, glsl fp16
  EXPECT_EQ(countOf(xml, "<testcase "), 4u) << xml;
  EXPECT_NE(xml.find("classname=\"brdfgen.check.keys.glsl.fp32.vulkan\""), std::string::npos) << xml;
}

TEST_F(JunitCli, PropertiesAndCompile) {
  const fs::path file = scratch("properties.xml");
  auto r = runCli("properties --preset gltf --lang glsl --precision fp32 --vectors 2000 --junit " + file.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  std::string xml = slurp(file.string());
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  EXPECT_EQ(countOf(xml, "<testsuite "), 1u);
  EXPECT_NE(xml.find("name=\"reciprocity at "), std::string::npos) << xml;

  r = runCli("compile --limit 3 --junit " + file.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  xml = slurp(file.string());
  EXPECT_EQ(schemaErrors(file), "") << xml;
  EXPECT_EQ(countsMismatch(xml), "") << xml;
  EXPECT_EQ(countOf(xml, "<testsuite "), 4u);  // 2 languages x 2 precisions
  EXPECT_EQ(countOf(xml, "<testcase "), 12u);
}

TEST(JunitCliErrors, UnwritablePathIsOneLineAndWritesNothing) {
  const std::string path = "/nonexistent-brdfgen-dir/out.xml";
  const auto r = runCli("compile --limit 1 --junit " + path);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace brdfgen
