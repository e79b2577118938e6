// Options that name a file or directory are tagged where they are defined, with what brdfgen
// does with the path (reads it, writes it). One rule then holds for every command, checked
// after parsing and before any work (checkFileOptions, called by main):
//  - every output file can be written (gen/io.h requireOutputFile: a missing or unwritable
//    directory, or a FIFO, device or directory at the path, is refused), every output
//    directory can be created;
//  - no output is an input of the same run (same device and inode, so a hard link or a
//    symbolic link to the include is refused as well as the include's own path);
//  - no two outputs of one run are the same file.
// Inputs themselves are read through gen/input_file.h. The tags also let a test enumerate
// every file option of every command (conformance/tests/test_file_options.cpp), so an option
// added with a tag is covered without a new test.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <vector>

namespace brdfgen::cli {

enum class FileRole {
  inputFile,   // read (gen/input_file.h)
  inputDir,    // a directory whose files are read (-I, golden --check)
  outputFile,  // written atomically (gen/io.h)
  outputDir,   // created if missing, files written into it as one set (compare, render --out)
};

// Tags `opt` (as returned by add_option) and returns it. The tags are kept by the option's
// address, so they belong to one CLI definition at a time: defineCommands forgets the tags of
// any earlier one first (an address of a destroyed app's option may be reused).
CLI::Option* fileOption(CLI::Option* opt, FileRole role);
void forgetFileOptions();
// The tag, or nullopt for an option that names no file.
std::optional<FileRole> fileRole(const CLI::Option* opt);

// The rule above, on the parsed options of `cmd`; UserError naming the options and the fix.
void checkFileOptions(const CLI::App& cmd);

}  // namespace brdfgen::cli
