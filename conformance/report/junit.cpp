#include "conformance/report/junit.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>

#include "conformance/properties/properties.h"
#include "conformance/report/check_report.h"
#include "gen/io.h"

namespace brdfgen::conformance::junit {

namespace {

std::string nowIso8601() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0 || !buf[0]) return "localhost";
  return buf;
}

// "brdfgen.check.lecture.glsl.fp32.vulkan": dashboards group cases by the dotted classname.
std::string classname(std::string_view command, std::string_view label, std::string_view lang,
                      std::string_view precision, std::string_view backend) {
  return fmt::format("brdfgen.{}.{}.{}.{}.{}", command, label, lang, precision, backend);
}

std::string suiteName(std::string_view label, std::string_view lang, std::string_view precision,
                      std::string_view backend) {
  return fmt::format("{} [{}, {}, {}]", label, lang, precision, backend);
}

Suite makeSuite(std::string name, std::vector<std::pair<std::string, std::string>> properties) {
  Suite s;
  s.name = std::move(name);
  s.properties = std::move(properties);
  s.timestamp = nowIso8601();
  return s;
}

// The suite of one variant under test on `backend`, its properties naming it; `device` when known.
Suite variantSuite(std::string_view command, const VariantUnderTest& v, std::string_view backend,
                   std::string_view device = {}) {
  std::vector<std::pair<std::string, std::string>> properties = {{"command", std::string(command)},
                                                                 {"label", v.label},
                                                                 {"key", v.key.str()},
                                                                 {"lang", std::string(name(v.lang))},
                                                                 {"precision", std::string(name(v.precision))},
                                                                 {"backend", std::string(backend)}};
  if (!device.empty()) properties.emplace_back("device", std::string(device));
  return makeSuite(suiteName(v.label, name(v.lang), name(v.precision), backend), std::move(properties));
}

std::string variantClassname(std::string_view command, const VariantUnderTest& v, std::string_view backend) {
  return classname(command, v.label, name(v.lang), name(v.precision), backend);
}

// The failing vectors of one category, as `check` prints them (hex-float inputs and results).
std::string failuresOf(const CheckResult& r, std::string_view category) {
  CheckResult only = r;
  only.failures.clear();
  for (const auto& f : r.failures)
    if (f.category == category) only.failures.push_back(f);
  if (only.failures.empty())
    return fmt::format("  none of the {} failing vectors kept is in this category (--failures N keeps more)\n",
                       r.failures.size());
  return formatFailures(only);
}

std::string notesOf(const CategoryTally& t) {
  std::string out;
  if (t.warn) out += fmt::format("{} of {} vectors passed with a warning\n", t.warn, t.vectors);
  if (t.modelNonFinite)
    out += fmt::format("the model itself is non-finite on {} vectors (a finding, not a failure)\n", t.modelNonFinite);
  if (t.unbounded) out += fmt::format("{} vectors where the precision allows any result\n", t.unbounded);
  return out;
}

std::string propertyResult(const PropertyRow& r) {
  if (r.isIntegral) {
    const auto& c = r.integral;
    return fmt::format(
        "at {}: device {:a} ({:.7g}) {} {:a} ({:.7g}): off by {:.3g}, tolerance {:.3g}; {} non-finite, "
        "{} nodes outside their interval",
        c.at, c.device, c.device, c.upperBound ? "vs bound" : "vs", c.expected, c.expected, c.deviation(),
        c.tolerance(), c.deviceNonFinite, c.outsideInterval);
  }
  const auto& c = r.count;
  return fmt::format(
      "at {}: {} violations of {} samples ({} more within precision), worst {:a} of the allowance; "
      "the model {}; {} non-finite",
      c.at, c.violations, c.samples, c.admitted, c.worst, c.modelHolds ? "holds" : "does not hold", c.deviceNonFinite);
}

}  // namespace

std::string escape(std::string_view text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (unsigned char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += attribute ? "&#10;" : "\n"; break;  // kept through attribute normalization
      case '\t': out += attribute ? "&#9;" : "\t"; break;
      case '\r': out += "&#13;"; break;
      default: out += (c < 0x20) ? '?' : static_cast<char>(c);
    }
  }
  return out;
}

void Report::addCheck(const CheckResult& r, std::string_view backend) {
  Suite s = makeSuite(suiteName(r.label, r.lang, r.precision, backend),
                      {{"command", command_},
                       {"label", r.label},
                       {"key", r.key},
                       {"lang", r.lang},
                       {"precision", r.precision},
                       {"backend", std::string(backend)},
                       {"device", r.device.name},
                       {"driver", r.device.driver + " " + r.device.driverInfo}});
  s.seconds = r.wallSeconds;
  const std::string cls = classname(command_, r.label, r.lang, r.precision, backend);
  for (const auto& t : r.categories) {
    Case c;
    c.classname = cls;
    c.name = t.category;
    c.systemOut = notesOf(t);
    if (t.fail) {
      c.kind = Case::Kind::failure;
      c.type = "tolerance";
      c.message = fmt::format("{} of {} vectors outside the tolerance ({} device NaN/inf); max relative error {:.3g}",
                              t.fail, t.vectors, t.deviceNonFinite, t.maxRelError);
      c.text = failuresOf(r, t.category);
    }
    s.cases.push_back(std::move(c));
  }
  suites_.push_back(std::move(s));
}

void Report::addSkippedCheck(const VariantUnderTest& v, std::string_view backend, const vectors::Selection& selection,
                             std::string_view why) {
  Suite s = variantSuite(command_, v, backend);
  const std::string cls = variantClassname(command_, v, backend);
  for (size_t i : selection.categories) {
    Case c;
    c.classname = cls;
    c.name = std::string(vectors::categories().at(i).name);
    c.kind = Case::Kind::skipped;
    c.message = std::string(why);
    s.cases.push_back(std::move(c));
  }
  suites_.push_back(std::move(s));
}

void Report::addSweep(const SweepRequest& req, const SweepResult& r, std::string_view backend,
                      std::string_view device) {
  const std::string label = command_ + "-keys";
  for (const auto& target : req.targets) {
    const std::string_view lang = name(target.lang), precision = name(target.precision);
    Suite s = makeSuite(suiteName(label, lang, precision, backend), {{"command", command_},
                                                                     {"keys", std::to_string(req.keys.size())},
                                                                     {"lang", std::string(lang)},
                                                                     {"precision", std::string(precision)},
                                                                     {"backend", std::string(backend)},
                                                                     {"device", std::string(device)}});
    // The sweep's wall time shared by its targets.
    s.seconds = req.targets.empty() ? 0 : r.seconds / static_cast<double>(req.targets.size());
    std::map<std::string, const SweepFailure*> failed;
    for (const auto& f : r.failures)
      if (f.target.lang == target.lang && f.target.precision == target.precision) failed[f.key.str()] = &f;
    const std::string cls = classname(command_, "keys", lang, precision, backend);
    for (const auto& key : req.keys) {
      Case c;
      c.classname = cls;
      c.name = key.str();
      if (auto it = failed.find(c.name); it != failed.end()) {
        const SweepFailure& f = *it->second;
        if (!f.error.empty()) {
          c.kind = Case::Kind::error;
          c.type = "could-not-run";
          c.message = f.error;
        } else {
          c.kind = Case::Kind::failure;
          c.type = "tolerance";
          for (const auto& t : f.result.categories)
            if (t.fail)
              c.message += fmt::format("{}{} ({} of {})", c.message.empty() ? "outside the tolerance: " : ", ",
                                       t.category, t.fail, t.vectors);
          c.text = formatFailures(f.result);
        }
      }
      s.cases.push_back(std::move(c));
    }
    suites_.push_back(std::move(s));
  }
}

void Report::addSkippedSweepTarget(const SweepRequest& req, Target target, std::string_view backend,
                                   std::string_view why) {
  const Language lang = target.lang;
  const Precision precision = target.precision;
  const std::string label = command_ + "-keys";
  Suite s =
      makeSuite(suiteName(label, name(lang), name(precision), backend), {{"command", command_},
                                                                         {"keys", std::to_string(req.keys.size())},
                                                                         {"lang", std::string(name(lang))},
                                                                         {"precision", std::string(name(precision))},
                                                                         {"backend", std::string(backend)}});
  const std::string cls = classname(command_, "keys", name(lang), name(precision), backend);
  for (const auto& key : req.keys) {
    Case c;
    c.classname = cls;
    c.name = key.str();
    c.kind = Case::Kind::skipped;
    c.message = std::string(why);
    s.cases.push_back(std::move(c));
  }
  suites_.push_back(std::move(s));
}

void Report::addProperties(const VariantUnderTest& v, std::string_view backend, std::string_view device,
                           const std::vector<PropertyRow>& rows) {
  Suite s = variantSuite(command_, v, backend, device);
  const std::string cls = variantClassname(command_, v, backend);
  for (const auto& r : rows) {
    Case c;
    c.classname = cls;
    c.name = fmt::format("{} at {}", r.property, r.isIntegral ? r.integral.at : r.count.at);
    const std::string result = propertyResult(r);
    if (!r.claim.claimed) {
      // A measurement, not a test: nothing was claimed, so nothing passed.
      c.kind = Case::Kind::skipped;
      c.message = fmt::format("not claimed ({}); measured: {}", r.claim.why,
                              !r.conclusive() ? "inconclusive"
                              : r.holds()     ? "holds here"
                                              : "does not hold");
    } else if (!r.conclusive()) {
      c.kind = Case::Kind::skipped;
      c.message = "claimed, but inconclusive: the precision allows any value at some node; " + result;
    } else if (!r.holds()) {
      c.kind = Case::Kind::failure;
      c.type = "property";
      c.message = fmt::format("claimed ({}) but does not hold", r.claim.why);
      c.text = result + "\n";
    } else {
      c.systemOut = result + "\n";
    }
    s.cases.push_back(std::move(c));
  }
  suites_.push_back(std::move(s));
}

void Report::addSkippedProperties(const VariantUnderTest& v, std::string_view backend, std::string_view why) {
  Suite s = variantSuite(command_, v, backend);
  Case c;
  c.classname = variantClassname(command_, v, backend);
  c.name = "properties";
  c.kind = Case::Kind::skipped;
  c.message = std::string(why);
  s.cases.push_back(std::move(c));
  suites_.push_back(std::move(s));
}

void Report::addCompile(const std::vector<VariantKey>& keys, const std::vector<Target>& targets,
                        const CompileSummary& summary) {
  constexpr std::string_view backend = "glslang+spirv-val";
  for (const auto& target : targets) {
    const std::string_view lang = name(target.lang), precision = name(target.precision);
    Suite s = makeSuite(suiteName("compile-keys", lang, precision, backend), {{"command", command_},
                                                                              {"keys", std::to_string(keys.size())},
                                                                              {"lang", std::string(lang)},
                                                                              {"precision", std::string(precision)},
                                                                              {"backend", std::string(backend)}});
    s.seconds = targets.empty() ? 0 : summary.seconds / static_cast<double>(targets.size());
    std::map<std::string, const CompileFailure*> failed;
    for (const auto& f : summary.failures)
      if (f.target.lang == target.lang && f.target.precision == target.precision) failed[f.key.str()] = &f;
    const std::string cls = classname(command_, "keys", lang, precision, "glslang");
    for (const auto& key : keys) {
      Case c;
      c.classname = cls;
      c.name = key.str();
      if (auto it = failed.find(c.name); it != failed.end()) {
        c.kind = Case::Kind::failure;
        c.type = "compile";
        c.message = it->second->message;
      }
      s.cases.push_back(std::move(c));
    }
    suites_.push_back(std::move(s));
  }
}

std::string Report::xml() const {
  struct Counts {
    size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  };
  auto count = [](const Suite& s) {
    Counts n;
    n.tests = s.cases.size();
    for (const auto& c : s.cases) {
      n.failures += c.kind == Case::Kind::failure;
      n.errors += c.kind == Case::Kind::error;
      n.skipped += c.kind == Case::Kind::skipped;
    }
    return n;
  };
  Counts all;
  double seconds = 0;
  for (const auto& s : suites_) {
    const Counts n = count(s);
    all.tests += n.tests;
    all.failures += n.failures;
    all.errors += n.errors;
    all.skipped += n.skipped;
    seconds += s.seconds;
  }
  const std::string host = escape(hostName());
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<testsuites name=\"brdfgen {}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" "
      "time=\"{:.3f}\">\n",
      escape(command_), all.tests, all.failures, all.errors, all.skipped, seconds);
  for (size_t i = 0; i < suites_.size(); ++i) {
    const Suite& s = suites_[i];
    const Counts n = count(s);
    out += fmt::format(
        "  <testsuite name=\"{}\" id=\"{}\" package=\"brdfgen.{}\" tests=\"{}\" failures=\"{}\" "
        "errors=\"{}\" skipped=\"{}\" time=\"{:.3f}\" timestamp=\"{}\" hostname=\"{}\">\n",
        escape(s.name), i, escape(command_), n.tests, n.failures, n.errors, n.skipped, s.seconds, s.timestamp, host);
    out += "    <properties>\n";
    for (const auto& [k, v] : s.properties)
      out += fmt::format("      <property name=\"{}\" value=\"{}\"/>\n", escape(k), escape(v));
    out += "    </properties>\n";
    for (const auto& c : s.cases) {
      out += fmt::format("    <testcase classname=\"{}\" name=\"{}\"", escape(c.classname), escape(c.name));
      const bool empty = c.kind == Case::Kind::passed && c.systemOut.empty();
      if (empty) {
        out += "/>\n";
        continue;
      }
      out += ">\n";
      switch (c.kind) {
        case Case::Kind::failure:
        case Case::Kind::error: {
          const char* tag = c.kind == Case::Kind::failure ? "failure" : "error";
          out += fmt::format("      <{} message=\"{}\" type=\"{}\">{}</{}>\n", tag, escape(c.message), escape(c.type),
                             escape(c.text, false), tag);
          break;
        }
        case Case::Kind::skipped: out += fmt::format("      <skipped message=\"{}\"/>\n", escape(c.message)); break;
        case Case::Kind::passed: break;
      }
      if (!c.systemOut.empty()) out += fmt::format("      <system-out>{}</system-out>\n", escape(c.systemOut, false));
      out += "    </testcase>\n";
    }
    out += "    <system-out/>\n    <system-err/>\n  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

void Report::write(const std::string& path) const { writeFileAtomically(path, xml()); }

}  // namespace brdfgen::conformance::junit
