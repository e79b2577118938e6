#include "conformance/render/compare_pictures.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "conformance/render/render.h"
#include "gen/io.h"

namespace brdfgen::render {
namespace {

std::string fileSafe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

}  // namespace

std::string writeComparePictures(const compare::CompareResult& result, backends::Backend& backend,
                                 const std::string& dir, int cell) {
  OutputSet set;
  const std::string md = addComparePictures(result, backend, dir, set, cell);
  set.commit();
  return md;
}

std::string addComparePictures(const compare::CompareResult& result, backends::Backend& backend, const std::string& dir,
                               OutputSet& set, int cell) {
  const SphereChart grid = roughnessMetalnessGrid();
  const std::vector<Light> lights = defaultLights();
  const Precision precision = parsePrecision(result.precision);
  std::vector<Shaded> shaded;
  std::vector<std::string> labels;
  for (const auto& v : result.variants) {
    VariantUnderTest t;
    t.key = v.variant.key;
    t.label = v.variant.label;
    t.lang = Language::glsl;  // the sphere shader is GLSL; the key is the same in both languages
    t.precision = precision;
    shaded.push_back(shadeSpheres(backend, t, grid, cell, lights));
    labels.push_back(v.variant.label);
  }
  const auto path = [&](const std::string& file) { return (std::filesystem::path(dir) / file).string(); };
  std::string md = "\n## Pictures\n\n";
  md += fmt::format(
      "Drawn by {} through the graphics pipeline (the GLSL include in a fragment shader, one analytic sphere per cell, "
      "{}; roughness across, metalness down; {}). Each PNG has a PFM of the exact floats beside it "
      "(docs/pictures.md).\n\n",
      result.device.name, result.precision, kToneMapName);
  md += "| variant | spheres | relative difference vs " + labels[result.baseline] + " |\n|---|---|---|\n";
  for (size_t i = 0; i < shaded.size(); ++i) {
    const std::string stem = "spheres-" + fileSafe(labels[i]);
    const std::string who = fmt::format("{} (glsl {}) on {}", labels[i], result.precision, result.device.name);
    set.add(path(stem + ".pfm"), encodePfm(shaded[i].radiance));
    set.add(path(stem + ".png"), encodePng(layoutChart(grid, shaded[i], cell, {who})));
    std::string diffCell = "baseline";
    if (i != result.baseline) {
      const std::string diffStem = "diff-" + fileSafe(labels[i]) + "-vs-" + fileSafe(labels[result.baseline]);
      const FloatImage diff = relativeDifference(shaded[i], shaded[result.baseline]);
      set.add(path(diffStem + ".pfm"), encodePfm(diff));
      set.add(path(diffStem + ".png"),
              encodePng(layoutVersus(grid, shaded[i], shaded[result.baseline], diff, cell, labels[i],
                                     labels[result.baseline],
                                     {fmt::format("{} vs {} (glsl {}) on {}", labels[i], labels[result.baseline],
                                                  result.precision, result.device.name)})));
      double worst = 0;
      size_t nonFinite = 0;
      for (size_t p = 0; p < diff.rgb.size(); p += 3) {
        if (!std::isfinite(diff.rgb[p]))
          ++nonFinite;
        else
          worst = std::max(worst, double(diff.rgb[p]));
      }
      diffCell = fmt::format("![{0}]({0}.png) max {1:.3g}{2}", diffStem, worst,
                             nonFinite ? fmt::format(", {} NaN/inf pixels", nonFinite) : "");
    }
    md += fmt::format("| {} | ![{}]({}.png) | {} |\n", labels[i], stem, stem, diffCell);
  }
  return md;
}

}  // namespace brdfgen::render
