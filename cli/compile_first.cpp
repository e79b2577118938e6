#include "cli/compile_first.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <thread>

#include "gen/crash_location.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace {

// How a child ended.
struct ChildEnd {
  enum Kind { compiled, crashed, cpuLimit, memoryLimit, wallLimit } kind = compiled;
  std::string how;  // for a crash: "Segmentation fault", "exit status 1"
};

// The child's exit status when an allocation failed under its memory limit.
constexpr int kOutOfMemoryStatus = 86;

// A sanitizer reserves terabytes of address space for its shadow memory: no address space
// limit there (the CPU and wall limits still hold).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kLimitAddressSpace = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kLimitAddressSpace = false;
#else
constexpr bool kLimitAddressSpace = true;
#endif
#else
constexpr bool kLimitAddressSpace = true;
#endif

// The address space mapped now (bytes), from /proc/self/statm; 0 when unknown.
size_t mappedBytes() {
  std::ifstream in("/proc/self/statm");
  size_t pages = 0;
  if (!(in >> pages)) return 0;
  return pages * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

void limitChild() {
  const rlimit cpu{kCompileChildCpuSeconds, kCompileChildCpuSeconds + 1};  // SIGXCPU, then SIGKILL
  ::setrlimit(RLIMIT_CPU, &cpu);
  if (kLimitAddressSpace) {
    const rlim_t as = mappedBytes() + kCompileChildMemoryBytes;
    const rlimit mem{as, as};
    ::setrlimit(RLIMIT_AS, &mem);
  }
}

ChildEnd runInChild(const std::function<void()>& compile, bool quiet) {
  std::fflush(stdout);
  std::fflush(stderr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return {};  // no child: the compile runs in-process only
  if (pid == 0) {
    if (quiet) {
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) dup2(null, 1), dup2(null, 2);
    }
    limitChild();
    try {
      compile();
    } catch (const std::bad_alloc&) {
      _exit(kOutOfMemoryStatus);
    } catch (...) {}
    _exit(0);
  }
  int status = 0;
  bool killed = false;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) return {};
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!killed && s > kCompileChildWallSeconds) {
      ::kill(pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(s < 1 ? 1 : 20));
  }
  if (killed) return {ChildEnd::wallLimit, ""};
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL))
    return {ChildEnd::cpuLimit, ""};
  if (WIFEXITED(status) && WEXITSTATUS(status) == kOutOfMemoryStatus) return {ChildEnd::memoryLimit, ""};
  // The child ends with 0 unless it crashed. A crash is a signal, or, in a sanitizer build,
  // the sanitizer's exit status (AddressSanitizer catches the SIGSEGV, reports it and exits
  // with 1), so any other end counts as a crash too.
  if (WIFSIGNALED(status)) return {ChildEnd::crashed, strsignal(WTERMSIG(status))};
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return {ChildEnd::crashed, fmt::format("exit status {}", WEXITSTATUS(status))};
  return {};
}

}  // namespace

void compileInChildFirst(const std::string& file, const std::string& text,
                         const std::function<void(const std::string&)>& compile) {
  const ChildEnd end = runInChild([&] { compile(text); }, false);
  switch (end.kind) {
    case ChildEnd::compiled: return;
    case ChildEnd::cpuLimit:
    case ChildEnd::wallLimit:
      // Not bisected: each probe could take as long again.
      throw UserError(fmt::format(
          "{}: glslang did not finish compiling it within {} (a macro that expands without end, or a very deep "
          "call chain?); simplify the include",
          file,
          end.kind == ChildEnd::cpuLimit ? fmt::format("{} s of CPU time", kCompileChildCpuSeconds)
                                         : fmt::format("{:g} s", kCompileChildWallSeconds)));
    case ChildEnd::memoryLimit:
      throw UserError(fmt::format(
          "{}: compiling it took more than {} MiB of memory (a macro that expands without end?); simplify the include",
          file, kCompileChildMemoryBytes >> 20));
    case ChildEnd::crashed: break;
  }
  // On a crash, the line that causes it: the include's prefixes are compiled in children too,
  // bisecting for the first line whose inclusion crashes. Quiet: a sanitizer's report of each
  // probe's crash would bury the one line.
  const size_t line = firstCrashingLine(text, [&](const std::string& prefix) {
    return runInChild([&] { compile(prefix); }, true).kind == ChildEnd::crashed;
  });
  throw UserError(crashMessage(file, text, line, end.how));
}

}  // namespace brdfgen::cli
