// The include front end: include text in, wrapped in the check kernel and compiled with
// glslang + validated with SPIRV-Tools (conformance/kernel/kernel.h) -> a kernel or one UserError
// (the compile error), never a crash. HLSL when the text mentions float3, fp16 when it
// mentions float16_t or half (so the golden includes are seeds of their own language).
//
// glslang itself crashes on some malformed input (fuzz/known-crashes/); brdfgen compiles a
// user's include in a child process first for that reason (cli/options.cpp), so such an
// input is a located error there, not a crash of brdfgen. This target does the same: each
// input is compiled first by a long-lived child process (forked once, again only after it
// died), whose fatal-signal handler looks at the frame that crashed. A crash inside glslang
// or SPIRV-Tools ends the child with kGlslangCrash and the input is skipped (rejected from
// the corpus, counted, printed). Every other input is then compiled here in-process, so
// coverage guides the fuzzer and a crash, sanitizer report or leak in brdfgen's own code
// (which also ends the child another way) is reported by libFuzzer as usual.
#include <execinfo.h>
#include <sanitizer/common_interface_defs.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "conformance/kernel/kernel.h"
#include "model/error.h"

namespace {

using namespace brdfgen;

constexpr int kGlslangCrash = 86;  // the child's exit status: the crash was inside glslang

// FUZZ_INCLUDE_SELF_TEST=1: this one input crashes in this file's own code (not glslang's), so
// FuzzersBrief can show that the child's guard skips glslang's crashes only.
constexpr const char* kSelfTestInput = "brdfgen fuzz self-test: a crash outside glslang";

void compile(const std::string& text) {
  static const bool selfTest = std::getenv("FUZZ_INCLUDE_SELF_TEST") != nullptr;
  if (selfTest && text == kSelfTestInput) *static_cast<volatile int*>(nullptr) = 1;
  const Language lang = text.find("float3") != std::string::npos ? Language::hlsl : Language::glsl;
  const Precision prec = text.find("float16_t") != std::string::npos || text.find("half") != std::string::npos
                             ? Precision::fp16
                             : Precision::fp32;
  try {
    const auto kernel = conformance::buildCheckKernel(text, lang, prec, conformance::Api::vulkan, "fuzz");
    if (kernel.spirv.empty()) __builtin_trap();
  } catch (const UserError&) {}
}

bool startsWith(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }

// Frames that say nothing about whose code crashed: libc, the C++ runtime, the sanitizers'
// runtime, this handler.
bool neutral(const char* module, const char* fn) {
  if (std::strstr(module, "libc.so") || std::strstr(module, "libstdc++") || std::strstr(module, "libgcc")) return true;
  for (const char* p : {"__sanitizer", "__asan", "__ubsan", "__interceptor", "__lsan", "std::", "__gnu_cxx::", "__cxa",
                        "__cxx", "operator new", "operator delete", "abort", "raise", "__restore_rt",
                        "(anonymous namespace)::onCrash", "backtrace", "_Unwind"})
    if (startsWith(fn, p)) return true;
  return std::strcmp(fn, "??") == 0 || fn[0] == '\0';
}

// glslang's and SPIRV-Tools' code (Debian's static libraries, linked into this binary).
bool glslangFrame(const char* fn) {
  for (const char* p :
       {"glslang::", "spv::", "spvtools::", "spv", "Sh", "TPpContext", "(anonymous namespace)::TGlslangToSpv",
        "(anonymous namespace)::TNoContractionPropagator", "yyparse", "yylex", "yy"})
    if (startsWith(fn, p)) return true;
  return false;
}

// brdfgen's code and this target's own: a crash whose innermost decided frame is one of these
// is brdfgen's, and fails the run.
bool ownFrame(const char* fn) {
  for (const char* p : {"brdfgen::", "(anonymous namespace)::compile", "(anonymous namespace)::serve",
                        "LLVMFuzzerTestOneInput", "fuzzer::", "main"})
    if (startsWith(fn, p)) return true;
  return false;
}

alignas(16) char altStack[1 << 20];  // the handler runs here (a stack overflow has no stack left)

void onCrash(int sig, siginfo_t*, void* ucontext) {
  void* frames[128];
  int n = backtrace(frames, 128);
  std::vector<void*> pcs;
#if defined(__x86_64__)
  pcs.push_back(reinterpret_cast<void*>(static_cast<ucontext_t*>(ucontext)->uc_mcontext.gregs[REG_RIP]));
#endif
  pcs.insert(pcs.end(), frames, frames + n);
  bool first = true;
  for (void* pc : pcs) {
    char module[512] = "", fn[1024] = "";
    // Return addresses point after the call; the faulting pc (first) is exact.
    void* at = first ? pc : static_cast<char*>(pc) - 1;
    first = false;
    __sanitizer_symbolize_pc(at, "%m", module, sizeof module);
    __sanitizer_symbolize_pc(at, "%f", fn, sizeof fn);
    if (neutral(module, fn)) continue;
    if (glslangFrame(fn)) _exit(kGlslangCrash);
    if (ownFrame(fn)) break;  // brdfgen's frame (or this target's): not glslang's crash
    // Anything else (a libc function the sanitizer runtime intercepts inside this binary, such
    // as vsnprintf's printf_common where glslang's recursion ran out of stack; fmt; libm) is
    // not who crashed: the next frame out decides.
  }
  // Not glslang's: die of the signal the ordinary way; the parent then reproduces it in-process.
  signal(sig, SIG_DFL);
  raise(sig);
  _exit(128 + sig);
}

void installCrashHandler() {
  stack_t ss{};
  ss.ss_sp = altStack;
  ss.ss_size = sizeof altStack;
  sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_sigaction = onCrash;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTRAP}) sigaction(sig, &sa, nullptr);
}

bool readAll(int fd, void* p, size_t n) {
  auto* c = static_cast<char*>(p);
  while (n > 0) {
    const ssize_t r = read(fd, c, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    c += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

bool writeAll(int fd, const void* p, size_t n) {
  auto* c = static_cast<const char*>(p);
  while (n > 0) {
    const ssize_t r = write(fd, c, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    c += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

// The child: reads [size][bytes], compiles, answers one byte; exits when the parent is gone.
[[noreturn]] void serve(int in, int out) {
  installCrashHandler();
  for (;;) {
    uint64_t size = 0;
    if (!readAll(in, &size, sizeof size)) _exit(0);
    std::string text(size, '\0');
    if (!readAll(in, text.data(), size)) _exit(0);
    compile(text);
    const char ok = 1;
    if (!writeAll(out, &ok, 1)) _exit(0);
  }
}

struct Child {
  pid_t pid = -1;
  int to = -1, from = -1;
};
Child child;
size_t skipped = 0;

bool startChild() {
  int down[2], up[2];
  if (pipe(down) != 0) return false;
  if (pipe(up) != 0) {
    close(down[0]);
    close(down[1]);
    return false;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    close(down[1]);
    close(up[0]);
    serve(down[0], up[1]);
  }
  close(down[0]);
  close(up[1]);
  child = {pid, down[1], up[0]};
  return true;
}

// The child's verdict on one input: true when it compiled (or threw) normally; false when
// it died; *glslang is set when the crash was inside glslang.
bool compiledInChild(const std::string& text, bool* glslang) {
  *glslang = false;
  if (child.pid < 0 && !startChild()) return true;  // no child: in-process only
  const uint64_t size = text.size();
  char ok = 0;
  if (writeAll(child.to, &size, sizeof size) && writeAll(child.to, text.data(), text.size()) &&
      readAll(child.from, &ok, 1))
    return true;
  close(child.to);
  close(child.from);
  int status = 0;
  while (waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {}
  child = {};
  *glslang = WIFEXITED(status) && WEXITSTATUS(status) == kGlslangCrash;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  signal(SIGPIPE, SIG_IGN);  // a child that died is seen by its status, not by a signal here
  std::atexit([] {
    if (skipped) std::fprintf(stderr, "fuzz_include: %zu input(s) skipped: glslang itself crashed on them\n", skipped);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool glslang = false;
  static const bool inProcessOnly = std::getenv("FUZZ_INCLUDE_NO_CHILD") != nullptr;  // to measure the child's cost
  const bool survived = inProcessOnly || compiledInChild(text, &glslang);
  if (glslang) {
    ++skipped;
    std::fprintf(stderr, "fuzz_include: skipped an input on which glslang itself crashes (%zu so far)\n", skipped);
    return -1;  // not added to the corpus
  }
  compile(text);  // a crash in brdfgen's code happens here again, where libFuzzer reports it
  if (!survived) {
    std::fprintf(stderr, "fuzz_include: the child compiling this input died outside glslang, here it did not\n");
    __builtin_trap();
  }
  return 0;
}
