#include "conformance/backends/cpu_backend.h"

#include <chrono>

#include "model/error.h"

namespace brdfgen::backends {
namespace {

class CpuProgram : public Program {
 public:
  explicit CpuProgram(KernelSource k) : k_(std::move(k)) {}
  double run(std::span<const float> in, std::span<float> out, uint32_t count, uint32_t) override {
    const auto t0 = std::chrono::steady_clock::now();
    k_.host(in, out, count);
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  }
  std::vector<double> time(uint32_t, uint32_t, int repeats, uint32_t) override {
    return std::vector<double>(static_cast<size_t>(repeats), -1.0);  // host timing is the benchmarks' job
  }

 private:
  KernelSource k_;
};

class CpuBackend : public Backend {
 public:
  CpuBackend() {
    info_.backend = "cpu";
    info_.name = "CPU reference (double, rounded to the kernel's format)";
    info_.type = "cpu";
    info_.driver = "brdfgen";
    info_.driverInfo = "model/ (the reference)";
    info_.apiVersion = "-";
    info_.shaderFloat16 = true;
  }
  const DeviceInfo& device() const override { return info_; }
  std::unique_ptr<Program> load(const KernelSource& k) override {
    if (!k.host) throw UserError("kernel '" + k.label + "' has no host implementation for the cpu backend");
    return std::make_unique<CpuProgram>(k);
  }

 private:
  DeviceInfo info_;
};

}  // namespace

std::vector<DeviceInfo> listCpuDevices() { return {CpuBackend().device()}; }
std::unique_ptr<Backend> openCpu() { return std::make_unique<CpuBackend>(); }

}  // namespace brdfgen::backends
