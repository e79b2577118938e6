// The Vulkan compute backend: one VkDevice with one compute queue; kernels are SPIR-V
// compute pipelines; buffers are persistently mapped and reused between runs.
//
// A Backend and its Programs are meant for one thread at a time (Programs of one
// Backend may run on different threads: queue submission is serialised). Programs may
// outlive the Backend that loaded them.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"

namespace brdfgen::backends {

// Every Vulkan physical device, in the loader's order (DeviceInfo::index is the position
// openVulkan accepts). Throws brdfgen::UserError when there is no usable Vulkan
// loader/ICD; a loader that sees no device gives an empty list.
std::vector<DeviceInfo> listVulkanDevices();

// Opens one device. selector: "" picks lavapipe when present (same results on every
// machine), else device 0; all digits picks that index; anything else picks the first
// device whose name or driver name contains it, ignoring case.
// Throws brdfgen::UserError (one line: problem and fix) when nothing matches or the
// device cannot be used.
std::unique_ptr<Backend> openVulkan(const std::string& selector);

// Where devices opened afterwards keep their VkPipelineCache between processes. `dir`
// nullopt (the default): $XDG_CACHE_HOME/brdfgen or ~/.cache/brdfgen; "": nowhere (an
// in-memory cache only, nothing read or written); a directory: DIR/vk-pipeline-cache-<the
// device's pipelineCacheUUID>.bin only (`--pipeline-cache DIR`), where a file that is
// truncated or whose VkPipelineCacheHeaderVersionOne (header size, version, vendorID,
// deviceID, pipelineCacheUUID) is not this device's is ignored with a one-line note on
// stderr, never handed to the driver. The file is written on close, atomically (temp file
// + rename).
void setPipelineCacheDir(std::optional<std::string> dir);

}  // namespace brdfgen::backends
