// The `cpu` backend: runs a kernel's host implementation (KernelSource::host) — for the
// suite that is the CPU reference itself, rounded to the kernel's format. It checks the
// harness: the reference's own value must always land inside the tolerance interval.
#pragma once
#include <memory>

#include "conformance/backends/backend.h"

namespace brdfgen::backends {

std::vector<DeviceInfo> listCpuDevices();
std::unique_ptr<Backend> openCpu();

}  // namespace brdfgen::backends
