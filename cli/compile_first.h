// A user's include is compiled once in a child process before brdfgen compiles it itself,
// by every command that takes one (check, properties, identify, render: IncludeOptions in
// cli/options.h). glslang 12 crashes on some valid and some malformed code, and some valid
// code makes it run for minutes or take gigabytes (nested macros, an 18 000-deep call chain),
// so the child runs under limits on its CPU time, its memory and its wall time. A crash is a
// located one-line error (gen/crash_location.h); a limit reached is a one-line error naming
// the limit. Either way it is exit 2 in bounded time, never a crash or a hang of brdfgen.
#pragma once
#include <functional>
#include <string>

namespace brdfgen::cli {

// The limits of the child's compile: far above what any include of a BRDF needs (a few
// hundred milliseconds, tens of MiB), far below what stalls a machine.
constexpr int kCompileChildCpuSeconds = 10;
constexpr double kCompileChildWallSeconds = 30;
constexpr size_t kCompileChildMemoryBytes = size_t{1} << 30;  // beyond what the process has mapped at fork

// Runs compile(text) in a child first; throws UserError naming `file` when the child crashed
// (with the first line whose inclusion crashes) or ran past a limit. Returns normally when the
// child compiled or threw: the caller then compiles in-process for the result or its error.
// Call it while the process is single-threaded (before any device is opened).
void compileInChildFirst(const std::string& file, const std::string& text,
                         const std::function<void(const std::string&)>& compile);

}  // namespace brdfgen::cli
