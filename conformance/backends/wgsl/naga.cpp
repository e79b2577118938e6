#include "conformance/backends/wgsl/naga.h"

#include <regex>

#include "conformance/backends/wgsl/node_worker.h"

namespace brdfgen::backends::wgsl {

NagaResult nagaSpirv(const std::string& wgsl) {
  const nlohmann::json reply = NodeWorker::instance().request({{"op", "naga"}, {"code", wgsl}});
  NagaResult r;
  if (reply.value("ok", false)) {
    r.ok = true;
    r.words = reply.at("words").get<std::vector<uint32_t>>();
    return r;
  }
  r.message = reply.value("error", std::string("naga failed"));
  // naga's report: "error: MESSAGE\n  ┌─ wgsl:LINE:COL\n ... ^ LABEL"; the first location is the error's.
  const std::string formatted = reply.value("formatted", std::string());
  static const std::regex where(R"(wgsl:(\d+):(\d+))");
  std::smatch m;
  if (std::regex_search(formatted, m, where)) {
    r.line = std::stoi(m[1].str());
    r.column = std::stoi(m[2].str());
  }
  static const std::regex label(R"(\^+ ([^\n]+))");
  if (std::regex_search(formatted, m, label) && m[1].str() != r.message) r.message += " (" + m[1].str() + ")";
  return r;
}

std::string nagaVersion() {
  try {
    return NodeWorker::instance().hello().value("naga", std::string());
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace brdfgen::backends::wgsl
