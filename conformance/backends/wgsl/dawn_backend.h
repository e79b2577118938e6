// Dawn (Chrome's WebGPU, npm `webgpu`) as a backend: WGSL modules compiled by Tint and run on
// the adapter Dawn opens (on this machine class its GL ES backend over Mesa's EGL, llvmpipe),
// through the run's Node worker. Dawn has no device timer here (no timestamp-query): run()
// reports no device time, time() the wall time per dispatch, measured in the worker.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"

namespace brdfgen::backends {

std::unique_ptr<Backend> openDawn(const std::string& device);
std::vector<DeviceInfo> listDawnDevices();

}  // namespace brdfgen::backends
