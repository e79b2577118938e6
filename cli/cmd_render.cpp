// `brdfgen render`: PNG pictures (and a PFM of the exact floats beside each) of one
// preset, variant or scene's BRDF, drawn by the device (docs/pictures.md).
#include <fmt/core.h>

#include <cmath>
#include <filesystem>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "conformance/backends/select.h"
#include "conformance/kernel/kernel.h"
#include "conformance/render/render.h"
#include "gen/compiler.h"
#include "gen/io.h"
#include "gen/scene.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::cli {
namespace {

struct RenderOptions {
  VariantOptions variants;
  IncludeOptions include;
  std::string scene, versus, out, device, stage = "compute";
  int size = 48;
  float roughness = 0.3f;
  double exposure = 1.0;
};

Stage stageOf(const std::string& s) {
  if (s == "compute") return Stage::compute;
  if (s == "fragment") return Stage::fragment;
  throw UserError("unknown stage '" + s + "'; --stage takes compute or fragment (the spheres always use fragment)");
}

// Each picture is a PNG and a PFM of its exact floats; every picture of a run is one set
// (gen/io.h), written only once the last is drawn: an error, a refusal or a signal on the way
// leaves no picture of this run beside an older run's.
void addPicture(OutputSet& set, const std::string& dir, const std::string& stem, const render::Canvas& png,
                const render::FloatImage& pfm, std::vector<std::string>& written) {
  const std::string base = (std::filesystem::path(dir) / stem).string();
  set.add(base + ".pfm", render::encodePfm(pfm));
  set.add(base + ".png", render::encodePng(png));
  written.push_back(base + ".png");
}

std::string safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

int runRender(const RenderOptions& o) {
  const Stage stage = stageOf(o.stage);
  if (o.out.empty()) throw UserError("render needs --out DIR: where the PNG and PFM files go");
  render::VariantUnderTest target;
  std::string includeStem;
  std::vector<render::Light> lights = render::defaultLights();
  std::string lightNote = "default lights (key upper left, fill right)";
  render::SphereChart grid = render::roughnessMetalnessGrid();
  if (!o.scene.empty()) {
    if (!o.variants.presetNames.empty() || !o.variants.variants.empty())
      throw UserError(
          "--scene takes the BRDF from the scene file (its preset or variant); drop --preset and --variant");
    const Scene scene = loadScene(o.scene);
    target.key = scene.key;
    target.label = scene.presetName.empty() ? "scene" : scene.presetName;
    target.lang = o.variants.langs.empty() ? scene.lang : parseLanguage(o.variants.langs[0]);
    target.precision = o.variants.precisions.empty() ? scene.precision : parsePrecision(o.variants.precisions[0]);
    std::vector<render::Light> fixed;
    int others = 0;
    for (const SceneLight& l : scene.lights) {
      if (l.type == LightType::directional && l.fixed) {
        render::Light x;
        for (int c = 0; c < 3; ++c) {
          x.toLight[c] = static_cast<float>(-l.direction[c]);
          x.radiance[c] = static_cast<float>(l.color[c] * l.intensity);
        }
        fixed.push_back(x);
      } else {
        others += l.count;
      }
    }
    if (!fixed.empty()) {
      lights = fixed;
      lightNote = fmt::format("the scene's {} fixed directional light(s)", fixed.size());
    }
    if (others) lightNote += fmt::format("; {} run-time or point/spot light(s) not drawn", others);
    // The grid spans what the scene's materials can be.
    const Range r = scene.material.roughness;
    const std::optional<double> metal = scene.material.metalness;
    const int rows = metal ? 1 : 3;
    grid = render::roughnessMetalnessGrid(6, rows);
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < 6; ++x) {
        render::Material& m = grid.cells[size_t(y) * 6 + x];
        m.roughness = static_cast<float>(r.min + (r.max - r.min) * x / 5.0);
        if (metal) m.metalness = static_cast<float>(*metal);
        if (scene.material.f0)
          for (int c = 0; c < 3; ++c) m.f0[c] = static_cast<float>((*scene.material.f0)[c]);
        else
          for (int c = 0; c < 3; ++c) m.f0[c] = 0.04f + (m.albedo[c] - 0.04f) * m.metalness;
        if (!scene.material.diffuse) m.albedo = {0, 0, 0};
        if (y == 0) grid.colLabels[x] = fmt::format("R {:.2f}", m.roughness);
        if (x == 0) grid.rowLabels[y] = fmt::format("M {:.2f}", m.metalness);
      }
  } else {
    const VariantUnderTest s = o.variants.single();
    target.key = s.key;
    target.label = s.label;
    target.lang = s.lang;
    target.precision = s.precision;
  }
  if (o.include.given()) {
    // Read and compiled (in a child first) as every command reads a user's include.
    target.includeText = o.include.load({target.key, target.label, target.lang, target.precision}).text;
    includeStem = std::filesystem::path(o.include.file).stem().string();
    target.label += " (" + std::filesystem::path(o.include.file).filename().string() + ")";
  }
  const CompilerWarmUp warmUp({target.lang});  // glslang's tables built while the device opens
  auto backend = backends::openBackend("vulkan", o.device);
  const std::string device = backend->device().name;
  const std::string who =
      fmt::format("{} ({} {}) on {}", target.label, name(target.lang), name(target.precision), device);
  const std::string stem =
      safe(includeStem.empty() ? target.label : target.label.substr(0, target.label.find(" (")) + "-" + includeStem);
  std::vector<std::string> written;
  OutputSet pictures;

  // 1. roughness x metalness grid, 2. the lecture's F0 chart: fragment shader, ray-sphere.
  const auto shaded = render::shadeSpheres(*backend, target, grid, o.size, lights);
  addPicture(pictures, o.out, stem + "-spheres",
             render::layoutChart(grid, shaded, o.size, {who, "fragment stage, " + lightNote}, o.exposure),
             shaded.radiance, written);
  const render::SphereChart f0 = render::f0Chart(o.roughness);
  const int f0Cell = std::max(o.size, 60);  // room for "Aluminium" under each sphere
  const auto f0Shaded = render::shadeSpheres(*backend, target, f0, f0Cell, lights);
  addPicture(pictures, o.out, stem + "-f0-chart",
             render::layoutChart(f0, f0Shaded, f0Cell, {who, "fragment stage, " + lightNote}, o.exposure),
             f0Shaded.radiance, written);

  // 3. lobes: f_r cos(theta) in the plane of incidence.
  render::Material metal;
  metal.albedo = metal.f0 = {0.95f, 0.95f, 0.95f};
  metal.metalness = 1;
  const auto lobes = render::computeLobes(*backend, target, stage, metal, {0.1f, 0.25f, 0.5f, 0.75f, 1.0f});
  addPicture(pictures, o.out, stem + "-lobes",
             render::layoutLobes(lobes, {who, fmt::format("{} stage; metal, F0 0.95, luminance of brdf_direct",
                                                          conformance::name(stage))}),
             lobes.asImage(), written);

  // 4. the check's error in tolerance units over (theta_v, theta_l).
  render::Material plastic;
  plastic.albedo = {0.8f, 0.3f, 0.2f};
  plastic.roughness = o.roughness;
  const auto errors = render::computeErrorMap(*backend, target, stage, plastic);
  addPicture(
      pictures, o.out, stem + "-error-map",
      render::layoutErrorMap(errors, {who, fmt::format("{} stage; albedo (0.8 0.3 0.2), F0 0.04, roughness {:.2f}",
                                                       conformance::name(stage), o.roughness)}),
      errors.asImage(), written);

  // 5. --versus: both grids and their relative difference.
  if (!o.versus.empty()) {
    render::VariantUnderTest other = target;
    other.key = presetKey(o.versus);
    other.label = o.versus;
    other.includeText.clear();
    const auto b = render::shadeSpheres(*backend, other, grid, o.size, lights);
    const auto diff = render::relativeDifference(shaded, b);
    addPicture(pictures, o.out, stem + "-vs-" + safe(o.versus),
               render::layoutVersus(grid, shaded, b, diff, o.size, target.label, o.versus,
                                    {fmt::format("{} vs {} ({} {}) on {}", target.label, o.versus, name(target.lang),
                                                 name(target.precision), device),
                                     grid.title + "; " + lightNote}),
               diff, written);
  }
  ensureDirectory(o.out);
  pictures.commit();
  for (const auto& w : written) fmt::print("wrote {} (and .pfm)\n", w);
  fmt::print("error map: {} inside, {} warn, {} fail of {} vectors ({} stage){}\n", errors.pass, errors.warn,
             errors.fail, errors.units.size(), conformance::name(stage),
             errors.fail ? ": FAIL (see the error map)" : "");
  return errors.fail ? 1 : 0;  // the error map is a check: exit 1 when a vector failed
}

}  // namespace

void addRender(CLI::App& app, Runner& run) {
  auto* cmd =
      app.add_subcommand("render", "pictures drawn by the device: sphere charts, lobes, error and difference maps");
  auto o = std::make_shared<RenderOptions>();
  o->variants.add(*cmd, /*multiple=*/false);
  fileOption(cmd->add_option("--scene", o->scene,
                             "take the BRDF, the lights and the material ranges from a scene file (TOML)"),
             FileRole::inputFile);
  o->include.add(*cmd, "draw your own include (defining brdf_direct) instead of the emitted one", /*nested=*/false);
  cmd->add_option("--versus", o->versus, "also draw PRESET's grid beside this one and their relative difference");
  fileOption(cmd->add_option("--out", o->out, "directory for the PNG and PFM files (created)"), FileRole::outputDir)
      ->required();
  // The numbers are checked on their text (nan, negative, huge: exit 2), so a picture is
  // never drawn from a value that makes it meaningless.
  cmd->add_option("--size", o->size, "pixels per sphere (default: 48)")->check(wholeNumber(4, 1024));
  cmd->add_option("--roughness", o->roughness, "roughness of the F0 chart and the error map (default: 0.3)")
      ->check(realNumber(0, 1));
  cmd->add_option("--exposure", o->exposure, "exposure before tone mapping the sphere charts (default: 1)")
      ->check(realNumber(0, 1e6, /*openLow=*/true));
  cmd->add_option("--stage", o->stage, "stage of the lobe plot and the error map: compute (default) or fragment");
  cmd->add_option("--device", o->device, "Vulkan device name substring or index (see `brdfgen devices`)");
  cmd->callback([&run, o] { run = [o] { return runRender(*o); }; });
}

}  // namespace brdfgen::cli
