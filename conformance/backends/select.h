// Opening a backend by name ("vulkan", "opengl") and listing every device of every backend.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"

namespace brdfgen::backends {

std::vector<std::string> backendNames();  // the ones this build has
std::unique_ptr<Backend> openBackend(const std::string& backend, const std::string& device);

struct DeviceListing {
  std::string backend;
  std::vector<DeviceInfo> devices;
  std::string unavailable;  // why the backend has no devices here, when it has none
};
std::vector<DeviceListing> listAllDevices();

}  // namespace brdfgen::backends
