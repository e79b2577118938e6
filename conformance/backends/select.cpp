#include "conformance/backends/select.h"

#include "conformance/backends/cpu_backend.h"
#include "conformance/backends/vulkan_backend.h"
#include "conformance/backends/wgsl/dawn_backend.h"
#include "conformance/backends/wgsl/node_worker.h"
#include "model/error.h"
#ifdef BRDFGEN_HAVE_OPENGL
#include "conformance/backends/opengl/backend.h"
#endif

namespace brdfgen::backends {

std::vector<std::string> backendNames() {
#ifdef BRDFGEN_HAVE_OPENGL
  return {"vulkan", "opengl", "dawn", "naga", "cpu"};
#else
  return {"vulkan", "dawn", "naga", "cpu"};
#endif
}

std::unique_ptr<Backend> openBackend(const std::string& backend, const std::string& device) {
  if (backend == "vulkan") return openVulkan(device);
  // naga compiles WGSL to SPIR-V (conformance/kernel/wgsl_kernel.cpp); the program runs on the Vulkan device.
  if (backend == "naga") return openVulkan(device);
  if (backend == "dawn") return openDawn(device);
  if (backend == "cpu") return openCpu();
#ifdef BRDFGEN_HAVE_OPENGL
  if (backend == "opengl") return openOpenGL(device);
#else
  if (backend == "opengl")
    throw UserError("this brdfgen was built without the opengl backend; install libegl-dev libgl-dev and rebuild");
#endif
  std::string names;
  for (const auto& n : backendNames()) names += (names.empty() ? "" : ", ") + n;
  throw UserError("unknown backend '" + backend + "'; backends are: " + names);
}

std::vector<DeviceListing> listAllDevices() {
  std::vector<DeviceListing> out;
  auto gather = [&](const std::string& name, auto list) {
    DeviceListing d{name, {}, {}};
    try {
      d.devices = list();
    } catch (const std::exception& e) {
      d.unavailable = e.what();
    }
    out.push_back(std::move(d));
  };
  gather("vulkan", [] { return listVulkanDevices(); });
#ifdef BRDFGEN_HAVE_OPENGL
  gather("opengl", [] { return listOpenGLDevices(); });
#endif
  gather("dawn", [] {
    if (std::string why = wgsl::NodeWorker::unavailableReason(); !why.empty()) throw UserError(why);
    return listDawnDevices();
  });
  gather("cpu", [] { return listCpuDevices(); });
  return out;
}

}  // namespace brdfgen::backends
