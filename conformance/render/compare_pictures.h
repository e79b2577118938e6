// `compare --out DIR`: the roughness x metalness sphere grid of every compared variant and
// its relative-difference map against the baseline, written beside report.md, and the
// Markdown section that links them (docs/pictures.md).
#pragma once
#include <string>

#include "conformance/backends/backend.h"
#include "conformance/compare/compare.h"
#include "gen/io.h"

namespace brdfgen::render {

// Writes spheres-<label>.png/.pfm per variant and diff-<label>-vs-<baseline>.png/.pfm per
// non-baseline variant into dir (atomically, each), and returns the "## Pictures" section.
std::string writeComparePictures(const compare::CompareResult& result, backends::Backend& backend,
                                 const std::string& dir, int cell = 40);
// The same files added to `set` instead (the caller commits them with the reports, one set).
std::string addComparePictures(const compare::CompareResult& result, backends::Backend& backend, const std::string& dir,
                               OutputSet& set, int cell = 40);

}  // namespace brdfgen::render
