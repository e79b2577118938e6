// Output that is never half-written: text goes to a temporary directory next to the target
// and is renamed over it only when complete; several files (an include and its manifest, a
// report set) are written as a set: all of them or none.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace brdfgen {

// Output paths (docs/backends.md, "Outputs"):
//  - a path that exists must be a regular file: devices (/dev/null, /dev/full), FIFOs,
//    sockets and directories are refused (UserError) and left untouched;
//  - a symbolic link is followed: the regular file it points to is replaced (its temporary
//    is staged in that file's directory) and the link itself stays; a link to anything but
//    a regular file, or to nothing, is refused like that thing;
//  - temporaries are removed on error and, once installOutputCleanupOnSignals() ran, on
//    SIGINT, SIGTERM and SIGHUP; a signal that arrives while a set is being renamed into
//    place takes effect after the last rename.

// Throws UserError naming the path and the fix when `path` cannot be an output file: its
// directory is missing, or it exists (after following symlinks) and is not a regular file.
// Call it before any work, so that a bad -o fails at once.
void requireOutputFile(const std::string& path);
// The same for an output directory (created later when missing): what exists of it must
// be a directory, and the nearest existing ancestor a writable directory.
void requireOutputDirectory(const std::string& path);

// Files written as a set: add() them, then commit() writes each into a temporary directory
// next to its target and, once every one is complete, renames them all into place. On an
// error nothing is renamed and every temporary is removed (UserError with the real errno).
class OutputSet {
 public:
  void add(const std::string& path, std::string contents);
  void commit() { commit({}); }
  // For tests: beforeRename(i) runs before the i-th rename (i = 0: all staged, none renamed).
  void commit(const std::function<void(size_t)>& beforeRename);
  bool empty() const { return files_.empty(); }

 private:
  struct File {
    std::string path, contents;
  };
  std::vector<File> files_;
};

// One file as a set of one.
void writeFileAtomically(const std::string& path, std::string_view contents);
// Inputs are read through gen/input_file.h (one reader for every kind of input file).

// Creates the directory (and parents) or throws UserError.
void ensureDirectory(const std::string& path);

// SIGINT/SIGTERM/SIGHUP remove the temporaries of output sets being written, then the
// process dies of the signal as it would have. Called once by the CLI's main.
void installOutputCleanupOnSignals();

}  // namespace brdfgen
