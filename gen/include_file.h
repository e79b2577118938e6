// The user's include as brdfgen reads it (`check/properties --include FILE -I DIR`): only
// regular files, at most kMaxIncludeBytes, not empty, text; a `#version` line is blanked
// (its line kept, so line numbers stay the user's) with a note. Nested `#include "name"`
// resolve only inside the -I directories (IncludeResolver), at most kMaxIncludeDepth deep,
// and a file that includes itself (directly or through others) is an error at its line.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace brdfgen {

constexpr size_t kMaxIncludeBytes = size_t{1} << 20;  // 1 MiB per file
constexpr int kMaxIncludeDepth = 16;                  // nested #include levels below the user's file

struct UserInclude {
  std::string path;                // as given (messages name it so)
  std::string text;                // the file, with a #version line blanked
  std::vector<std::string> dirs;   // -I, in order
  std::vector<std::string> notes;  // "FILE:LINE: note: ..." for stderr
};

// Reads one include file: UserError "FILE is empty", "FILE is not a regular file", "FILE
// is larger than 1 MiB", "FILE is not text (NUL byte at line N)", or cannot be read.
std::string readIncludeFile(const std::string& path);

// The user's include and its -I directories (each must be a directory).
UserInclude loadUserInclude(const std::string& path, const std::vector<std::string>& dirs);

// Blanks `#version ...` lines (keeping the newline); returns the 1-based line numbers blanked.
std::vector<int> stripVersionLines(std::string& text);

// Resolves `#include "name"` from the user's include or its nested files. The top of the
// chain is the user's file; depth is glslang's inclusion depth of the requested file
// relative to that file (1: included by the user's file).
class IncludeResolver {
 public:
  IncludeResolver(std::string topFile, std::vector<std::string> dirs);
  struct Resolved {
    std::string path;   // the file found (dir/name, as the user would write it)
    std::string text;   // its contents (#version blanked)
    std::string error;  // set instead when it cannot be included: the reason and the fix
  };
  Resolved resolve(const std::string& name, int depth);

 private:
  std::string top_;
  std::vector<std::string> dirs_;
  std::vector<std::string> chain_;  // canonical paths: chain_[0] the top file, chain_[d] at depth d
};

}  // namespace brdfgen
