#include "conformance/backends/wgsl/node_worker.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

#include "conformance/backends/backend.h"

extern char** environ;

namespace brdfgen::backends::wgsl {

namespace fs = std::filesystem;

namespace {

// Where the worker script and the npm packages are: the source tree's (package.json and
// package-lock.json at its root, installed there by `.ci/setup` with `npm ci`), or
// BRDFGEN_NODE_ROOT's.
fs::path root() {
  if (const char* r = std::getenv("BRDFGEN_NODE_ROOT"); r && *r) return r;
  return BRDFGEN_SOURCE_ROOT;
}

std::string nodeBinary() {
  if (const char* n = std::getenv("BRDFGEN_NODE"); n && *n) return n;
  return "node";
}

bool onPath(const std::string& exe) {
  if (exe.find('/') != std::string::npos) return ::access(exe.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  for (size_t start = 0; start <= p.size();) {
    size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    const fs::path dir = p.substr(start, end - start).empty() ? "." : p.substr(start, end - start);
    if (::access((dir / exe).c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

constexpr const char* kInstall = "run `bash .ci/setup` (it installs Node.js and `npm ci`s package-lock.json)";

}  // namespace

std::string NodeWorker::unavailableReason() {
  if (!onPath(nodeBinary())) return "the WGSL backends need Node.js (`" + nodeBinary() + "` not found): " + kInstall;
  for (const char* pkg : {"webgpu", "naga-wasm"})
    if (!fs::exists(root() / "node_modules" / pkg / "package.json"))
      return std::string("the WGSL backends need the npm package ") + pkg + " in " +
             (root() / "node_modules").string() + ": " + kInstall;
  if (!fs::exists(root() / "conformance/backends/wgsl/worker.mjs"))
    return "the WGSL worker script is missing from " + root().string();
  return "";
}

NodeWorker& NodeWorker::instance() {
  static std::mutex mutex;
  static std::unique_ptr<NodeWorker> worker;
  static std::string failure;
  std::lock_guard<std::mutex> lock(mutex);
  if (worker) return *worker;
  if (!failure.empty()) throw WorkerUnavailable(failure);
  if (std::string why = unavailableReason(); !why.empty()) {
    failure = why;
    throw WorkerUnavailable(why);
  }
  worker.reset(new NodeWorker());
  return *worker;
}

NodeWorker::NodeWorker() {
  std::string tmpl = (fs::temp_directory_path() / "brdfgen-wgsl-XXXXXX").string();
  if (!::mkdtemp(tmpl.data()))
    throw std::runtime_error("cannot create a directory for the WGSL worker in " + fs::temp_directory_path().string() +
                             ": " + std::strerror(errno));
  dir_ = tmpl;
  int toChild[2], fromChild[2];
  if (::pipe2(toChild, O_CLOEXEC) != 0 || ::pipe2(fromChild, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const std::string log = (dir_ / "worker.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, toChild[0], 0);
  posix_spawn_file_actions_adddup2(&actions, fromChild[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const std::string node = nodeBinary();
  const std::string script = (root() / "conformance/backends/wgsl/worker.mjs").string();
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  // Dawn's GL ES backend opens Mesa's EGL without a display.
  if (!std::getenv("EGL_PLATFORM")) env.emplace_back("EGL_PLATFORM=surfaceless");
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = {node, "--expose-gc", script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = node.find('/') != std::string::npos
                     ? ::posix_spawn(&pid, node.c_str(), &actions, nullptr, argv.data(), envp.data())
                     : ::posix_spawnp(&pid, node.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(toChild[0]);
  ::close(fromChild[1]);
  if (rc != 0) {
    ::close(toChild[1]);
    ::close(fromChild[0]);
    throw WorkerUnavailable("cannot start " + node + ": " + std::strerror(rc) + ": " + kInstall);
  }
  pid_ = pid;
  in_ = toChild[1];
  out_ = fromChild[0];
  hello_ = request({{"op", "hello"}});
}

NodeWorker::~NodeWorker() {
  if (in_ >= 0) ::close(in_);
  if (out_ >= 0) ::close(out_);
  if (pid_ > 0) {
    // Closing stdin ends the worker; one that hangs in a driver is killed.
    for (int i = 0; i < 50; ++i) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      ::usleep(20000);
    }
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

// "exited with status 1", "was killed by Segmentation fault", after its stdout closed.
std::string NodeWorker::howItEnded() {
  int status = 0;
  for (int i = 0; i < 100; ++i) {
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      if (WIFSIGNALED(status)) return std::string("was killed by ") + ::strsignal(WTERMSIG(status));
      return "exited with status " + std::to_string(WEXITSTATUS(status));
    }
    ::usleep(10000);
  }
  return "closed its output";
}

nlohmann::json NodeWorker::request(nlohmann::json req) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  auto logTail = [&] {
    std::ifstream in(dir_ / "worker.log");
    std::string all((std::istreambuf_iterator<char>(in)), {});
    if (all.size() > 400) all = "..." + all.substr(all.size() - 400);
    return all.empty() ? std::string() : " (worker's stderr: " + all + ")";
  };
  if (dead_) throw DeviceFailure("the WGSL worker (Node.js) stopped earlier in this run");
  const uint64_t id = next_++;
  req["id"] = id;
  const std::string line = req.dump() + "\n";
  for (size_t done = 0; done < line.size();) {
    const ssize_t n = ::write(in_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      dead_ = true;
      throw DeviceFailure("the WGSL worker (Node.js) is gone" + logTail());
    }
    done += static_cast<size_t>(n);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(deviceTimeout());
  for (;;) {
    if (const size_t nl = buffered_.find('\n'); nl != std::string::npos) {
      const std::string got = buffered_.substr(0, nl);
      buffered_.erase(0, nl + 1);
      nlohmann::json reply = nlohmann::json::parse(got, nullptr, false);
      if (reply.is_discarded()) {
        dead_ = true;
        throw DeviceFailure("the WGSL worker wrote a line that is not JSON: " + got.substr(0, 200) + logTail());
      }
      if (reply.value("id", uint64_t{0}) != id) continue;  // a reply to an abandoned request
      return reply;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      dead_ = true;
      throw DeviceFailure("device did not finish in " + std::to_string(static_cast<int>(deviceTimeout())) +
                          " s: the WGSL worker (Node.js) did not answer `" + req.value("op", std::string()) + "`" +
                          logTail());
    }
    pollfd p{out_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<int64_t>(left.count(), 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    char buf[65536];
    const ssize_t n = ::read(out_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      dead_ = true;
      throw DeviceFailure("the WGSL worker (Node.js) " + howItEnded() + logTail());
    }
    buffered_.append(buf, static_cast<size_t>(n));
  }
}

}  // namespace brdfgen::backends::wgsl
