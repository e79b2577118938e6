// Where in an include glslang crashes. glslang 12 crashes on some valid code (the constant
// folding of a swizzle of a half4 constructor, as Unity's URP writes kDielectricSpec.a) and on
// some malformed code (the include fuzzer's finds, fuzz/known-crashes/). A crash cannot be
// caught in-process, so the caller compiles each probe in a child process (cli/options.cpp);
// this file is the text side: the prefixes it compiles, the bisection over them and the
// located message.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

namespace brdfgen {

// The include's first `lines` lines; `closed` appends a `}` for each brace left open and an
// `#endif` for each conditional left open, so that a prefix that stops inside a function or
// the include guard still reaches the parser's end of the function.
std::string includePrefix(const std::string& text, size_t lines, bool closed);

size_t lineCount(const std::string& text);

// The first line whose inclusion makes `crashes` true: the smallest k for which the k-line
// prefix, raw or closed, crashes (bisection: a crash needs its line to be read, so prefixes
// past it crash too). 0 when no proper prefix crashes (the crash needs the whole include, as
// a crash in the back end after parsing does).
size_t firstCrashingLine(const std::string& text, const std::function<bool(const std::string&)>& crashes);

// The one-line error for a crash located at `line` of `file` (0: not located), `how` the way
// the child ended ("Segmentation fault"): names the macro the line uses where it uses one, and
// gives the hint about declaration syntax only where the line declares a function or struct.
std::string crashMessage(const std::string& file, const std::string& text, size_t line, const std::string& how);

}  // namespace brdfgen
