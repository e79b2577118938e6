// The one Node.js process of a brdfgen run that hosts the WGSL compilers (Dawn's Tint, naga):
// started on first use, spoken to in JSON lines over pipes (worker.mjs says the protocol),
// ended with the run. Bulk floats go through files in the worker's own temporary directory.
#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "model/error.h"

namespace brdfgen::backends::wgsl {

// Node or the packages are missing: bad setup (exit 2), naming what to install; check skips the
// WGSL paths with this reason instead (unavailableReason()).
class WorkerUnavailable : public UserError {
 public:
  using UserError::UserError;
};

class NodeWorker {
 public:
  // The run's worker, started on first call; throws WorkerUnavailable when Node or the npm
  // packages are missing, naming what to install.
  static NodeWorker& instance();
  // Why the worker cannot run here ("" when it can), without starting it.
  static std::string unavailableReason();

  // One request and its reply; the reply's "ok" is the caller's to read. Throws
  // backends::DeviceFailure when the worker does not answer within the device timeout or dies.
  nlohmann::json request(nlohmann::json req);
  const std::filesystem::path& scratch() const { return dir_; }
  const nlohmann::json& hello() const { return hello_; }

  ~NodeWorker();
  NodeWorker(const NodeWorker&) = delete;
  NodeWorker& operator=(const NodeWorker&) = delete;

 private:
  NodeWorker();
  std::string howItEnded();
  int pid_ = -1, in_ = -1, out_ = -1;
  uint64_t next_ = 1;
  std::string buffered_;
  std::filesystem::path dir_;
  nlohmann::json hello_;
  bool dead_ = false;
};

}  // namespace brdfgen::backends::wgsl
