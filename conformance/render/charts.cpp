#include "conformance/render/render.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

namespace brdfgen::render {
namespace {

std::array<float, 3> normalized(std::array<float, 3> v) {
  const double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
  return {float(v[0] / len), float(v[1] / len), float(v[2] / len)};
}

}  // namespace

std::vector<Light> defaultLights() {
  return {{normalized({-0.5f, 0.6f, 0.62f}), {1.8f, 1.76f, 1.66f}},
          {normalized({0.8f, -0.1f, 0.6f}), {0.35f, 0.38f, 0.45f}}};
}

SphereChart roughnessMetalnessGrid(int cols, int rows, std::array<float, 3> albedo) {
  SphereChart chart;
  chart.title = "roughness across, metalness down";
  chart.cols = cols;
  chart.rows = rows;
  for (int y = 0; y < rows; ++y) {
    const float metal = rows > 1 ? float(y) / float(rows - 1) : 0.0f;
    chart.rowLabels.push_back(fmt::format("M {:.2f}", metal));
    for (int x = 0; x < cols; ++x) {
      const float rough = cols > 1 ? 0.05f + 0.95f * float(x) / float(cols - 1) : 0.5f;
      if (y == 0) chart.colLabels.push_back(fmt::format("R {:.2f}", rough));
      Material m;
      m.name = fmt::format("r{:.2f} m{:.2f}", rough, metal);
      m.albedo = albedo;
      m.roughness = rough;
      m.metalness = metal;
      for (int c = 0; c < 3; ++c) m.f0[c] = 0.04f + (albedo[c] - 0.04f) * metal;
      chart.cells.push_back(m);
    }
  }
  return chart;
}

SphereChart f0Chart(float roughness) {
  // ../shared/seed/pbr-direct-light-lecture.md, "F0 charts" (and "Plastic F0 = 0.04").
  const std::pair<const char*, float> dielectrics[] = {
      {"Ice", 0.017908907f},  {"Alcohol", 0.01995505f},  {"Water", 0.020373188f},  {"Milk", 0.022181983f},
      {"Skin", 0.028f},       {"Plastic", 0.04f},        {"Glass", 0.04f},         {"Quartz", 0.045593921f},
      {"Ruby", 0.077271957f}, {"Crystal", 0.111111111f}, {"Diamond", 0.171968833f}};
  const std::pair<const char*, std::array<float, 3>> metals[] = {
      {"Silver", {0.971519f, 0.959915f, 0.915324f}},   {"Aluminium", {0.913183f, 0.921494f, 0.924524f}},
      {"Gold", {1.0f, 0.765557f, 0.336057f}},          {"Copper", {0.955008f, 0.637427f, 0.538163f}},
      {"Chromium", {0.549585f, 0.556114f, 0.554256f}}, {"Nickel", {0.659777f, 0.608679f, 0.525649f}},
      {"Titanium", {0.541931f, 0.496791f, 0.449419f}}, {"Cobalt", {0.662124f, 0.654864f, 0.633732f}},
      {"Platinum", {0.672411f, 0.637331f, 0.585456f}}};
  SphereChart chart;
  chart.title = fmt::format("lecture F0 chart, roughness {:.2f}: dielectrics (albedo 0.05), metals", roughness);
  chart.cols = static_cast<int>(std::size(dielectrics));
  chart.rows = 2;
  for (const auto& [label, f0] : dielectrics) {
    Material m;
    m.name = label;
    m.albedo = {0.05f, 0.05f, 0.05f};  // dark, so the specular difference between F0s shows
    m.roughness = roughness;
    m.metalness = 0;
    m.f0 = {f0, f0, f0};
    chart.cells.push_back(m);
  }
  for (int i = 0; i < chart.cols; ++i) {
    Material m;
    if (i < static_cast<int>(std::size(metals))) {
      m.name = metals[i].first;
      m.albedo = m.f0 = metals[i].second;
      m.metalness = 1;
    } else {
      m.name = "";  // an empty cell: black albedo, no F0
      m.albedo = m.f0 = {0, 0, 0};
      m.metalness = 1;
    }
    m.roughness = roughness;
    chart.cells.push_back(m);
  }
  return chart;
}

}  // namespace brdfgen::render
