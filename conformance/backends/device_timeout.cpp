// The device watchdog's one setting (backend.h), apart from the backends that read it, so that a
// unit which only builds kernels (the include fuzzer) links without a device backend.
#include <atomic>

#include "conformance/backends/backend.h"

namespace brdfgen::backends {

namespace {
std::atomic<double> gDeviceTimeout{kDefaultDeviceTimeout};
}
void setDeviceTimeout(double seconds) { gDeviceTimeout.store(seconds); }
double deviceTimeout() { return gDeviceTimeout.load(); }

}  // namespace brdfgen::backends
