// JUnit XML of check, check --full/--limit, properties and compile, for CI dashboards
// (Jenkins, GitLab, GitHub test reports): `--junit FILE` (docs/integration.md).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "conformance/check/check.h"
#include "conformance/check/compile_matrix.h"
#include "conformance/check/sweep.h"
#include "conformance/variant_under_test.h"

namespace brdfgen::conformance {

// The document Report writes:
//   <testsuites name="brdfgen check" tests failures errors skipped time>
//     <testsuite name="lecture [glsl, fp32, vulkan]" tests failures errors skipped time timestamp hostname>
//       <properties> key, label, lang, precision, backend, device, driver </properties>
//       <testcase classname="brdfgen.check.lecture.glsl.fp32.vulkan" name="grazing" time>
//         <failure message="3 of 4096 vectors outside the tolerance" type="tolerance">the first
//           failing vectors, inputs and results in hex-float</failure>
//       </testcase>
//       <testcase ... name="random"><skipped message="the device has no shaderFloat16"/></testcase>
//
// One testsuite per preset/variant x target (language, precision, backend); one testcase per
// vector category (check), per key (check --full/--limit, compile) or per property
// (properties). A target that cannot run is a suite of <skipped> cases with the reason, never
// a pass. The schema the output follows is conformance/tests/junit.xsd.

struct PropertyRow;

namespace junit {

struct Case {
  enum class Kind { passed, failure, error, skipped };
  std::string classname, name;
  Kind kind = Kind::passed;
  std::string message, type, text;  // failure/error: message, type and body; skipped: message
  std::string systemOut;            // notes on a passing case (warnings, model findings)
};

struct Suite {
  std::string name;
  std::vector<std::pair<std::string, std::string>> properties;
  std::vector<Case> cases;
  double seconds = 0;
  std::string timestamp;  // when it was added, ISO 8601 UTC without zone (as Ant writes it)
};

// Everything one command ran, written as one document.
class Report {
 public:
  explicit Report(std::string command) : command_(std::move(command)) {}

  // check: one run (`backend` as --backend names it: vulkan, opengl, cpu).
  void addCheck(const CheckResult& r, std::string_view backend);
  // check: a run that could not start, one skipped case per category of `selection`.
  void addSkippedCheck(const VariantUnderTest& variant, std::string_view backend, const vectors::Selection& selection,
                       std::string_view why);
  // check --full/--limit: one suite per target, one case per key.
  void addSweep(const SweepRequest& req, const SweepResult& r, std::string_view backend, std::string_view device);
  void addSkippedSweepTarget(const SweepRequest& req, Target target, std::string_view backend, std::string_view why);
  // properties: one suite per run, one case per row.
  void addProperties(const VariantUnderTest& variant, std::string_view backend, std::string_view device,
                     const std::vector<PropertyRow>& rows);
  void addSkippedProperties(const VariantUnderTest& variant, std::string_view backend, std::string_view why);
  // compile: one suite per target, one case per key.
  void addCompile(const std::vector<VariantKey>& keys, const std::vector<Target>& targets, const CompileSummary& s);

  const std::vector<Suite>& suites() const { return suites_; }
  std::string xml() const;
  // Atomically (gen/io.h writeFileAtomically); throws UserError on an unwritable path.
  void write(const std::string& path) const;

 private:
  std::string command_;
  std::vector<Suite> suites_;
};

// XML-escapes text for an attribute (newlines and tabs as character references, so they
// survive attribute normalization) or for element content; control characters XML 1.0
// cannot hold become '?'.
std::string escape(std::string_view text, bool attribute = true);

}  // namespace junit
}  // namespace brdfgen::conformance
