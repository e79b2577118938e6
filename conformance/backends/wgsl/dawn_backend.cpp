#include "conformance/backends/wgsl/dawn_backend.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>

#include "conformance/backends/wgsl/node_worker.h"
#include "model/error.h"

namespace brdfgen::backends {

namespace {

using wgsl::NodeWorker;

DeviceInfo infoOf(const nlohmann::json& a) {
  DeviceInfo d;
  d.backend = "dawn";
  d.index = 0;
  const std::string description = a.value("description", std::string());
  d.name = a.value("device", std::string());
  if (d.name.empty()) d.name = description;
  d.driver = a.value("architecture", std::string());
  d.type =
      d.name.find("llvmpipe") != std::string::npos || d.name.find("SwiftShader") != std::string::npos ? "cpu" : "other";
  d.driverInfo = description;
  d.apiVersion = "WebGPU (Dawn, " + a.value("backend", std::string("?")) + " backend)";
  d.shaderFloat16 = a.value("shaderF16", false);
  return d;
}

// The worker's Dawn adapter, or a UserError saying why there is none.
const nlohmann::json& adapter() {
  const nlohmann::json& hello = NodeWorker::instance().hello();
  if (!hello.contains("dawn") || hello["dawn"].is_null())
    throw UserError("Dawn opened no adapter: " + hello.value("dawnError", std::string("unknown reason")));
  return hello["dawn"];
}

std::string wordCompileError(const KernelSource& k, const nlohmann::json& reply) {
  const std::string& shown = k.sourceNames.size() > 1 ? k.sourceNames[1] : k.label;
  if (reply.contains("messages"))
    for (const auto& m : reply["messages"])
      if (m.value("type", std::string()) == "error") {
        const int line = m.value("line", 0), column = m.value("column", 0);
        const std::string message = m.value("message", std::string());
        if (line >= 1 && line <= static_cast<int>(k.wgslIncludeLines))
          return fmt::format("{}:{}:{}: {}", shown, line, column, message);
        if (message.find("brdf_direct") != std::string::npos)
          return fmt::format("{} defines no brdf_direct the check kernel can call with its types (Tint: {})", shown,
                             message);
        return fmt::format("{}: the kernel after the include does not compile on Dawn (kernel line {}): {}", shown,
                           line - static_cast<int>(k.wgslIncludeLines), message);
      }
  return fmt::format("{}: Dawn refused the pipeline: {}", shown, reply.value("error", std::string("unknown error")));
}

class DawnProgram final : public Program {
 public:
  DawnProgram(int id, uint32_t localSize, std::string label)
      : id_(id), localSize_(localSize), label_(std::move(label)) {}

  double run(std::span<const float> input, std::span<float> output, uint32_t count, uint32_t seed) override {
    NodeWorker& w = NodeWorker::instance();
    const auto in = w.scratch() / fmt::format("in-{}.bin", id_), out = w.scratch() / fmt::format("out-{}.bin", id_);
    if (!input.empty()) {
      std::ofstream f(in, std::ios::binary | std::ios::trunc);
      f.write(reinterpret_cast<const char*>(input.data()), static_cast<std::streamsize>(input.size_bytes()));
      if (!f.flush()) throw std::runtime_error("cannot write " + in.string());
    }
    const nlohmann::json reply = w.request({{"op", "dawnRun"},
                                            {"program", id_},
                                            {"count", count},
                                            {"seed", seed},
                                            {"localSize", localSize_},
                                            {"inFile", in.string()},
                                            {"inFloats", input.size()},
                                            {"outFile", out.string()},
                                            {"outFloats", output.size()}});
    if (!reply.value("ok", false))
      throw DeviceFailure("Dawn failed to run '" + label_ + "': " + reply.value("error", std::string("unknown")));
    std::ifstream f(out, std::ios::binary);
    f.read(reinterpret_cast<char*>(output.data()), static_cast<std::streamsize>(output.size_bytes()));
    if (f.gcount() != static_cast<std::streamsize>(output.size_bytes()))
      throw DeviceFailure("Dawn's worker wrote a short output for '" + label_ + "'");
    lastWallNs_ = reply.value("wallNs", 0.0);
    return -1;  // no device timer on this adapter
  }

  std::vector<double> time(uint32_t count, uint32_t outputFloats, int repeats, uint32_t seed) override {
    std::vector<float> out(outputFloats);
    std::vector<double> ns;
    for (int r = 0; r < repeats; ++r) {
      run({}, out, count, seed);
      ns.push_back(lastWallNs_);  // wall time per dispatch, with the read-back
    }
    return ns;
  }

 private:
  int id_;
  uint32_t localSize_;
  std::string label_;
  double lastWallNs_ = 0;
};

class DawnBackend final : public Backend {
 public:
  DawnBackend() : info_(infoOf(adapter())) {}
  const DeviceInfo& device() const override { return info_; }
  std::unique_ptr<Program> load(const KernelSource& k) override {
    if (k.wgsl.empty()) throw UserError("the dawn backend runs WGSL kernels only; use --lang wgsl");
    if (k.usesFloat16 && !info_.shaderFloat16)
      throw UserError("the Dawn adapter '" + info_.name + "' has no shader-f16: fp16 WGSL cannot run there");
    const nlohmann::json reply =
        NodeWorker::instance().request({{"op", "dawnLoad"}, {"code", k.wgsl}, {"label", k.label}});
    if (!reply.value("ok", false)) throw UserError(wordCompileError(k, reply));
    return std::make_unique<DawnProgram>(reply.at("program").get<int>(), k.localSizeX, k.label);
  }

 private:
  DeviceInfo info_;
};

}  // namespace

std::unique_ptr<Backend> openDawn(const std::string& device) {
  if (!device.empty() && device != "0")
    throw UserError("Dawn opens one adapter here (device 0); --device '" + device + "' names none");
  return std::make_unique<DawnBackend>();
}

std::vector<DeviceInfo> listDawnDevices() { return {infoOf(adapter())}; }

}  // namespace brdfgen::backends
