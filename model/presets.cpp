#include "model/presets.h"

#include "model/error.h"

namespace brdfgen {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = {
      {"lecture",
       "ndf=ggx,remap=squared,clamp=lecture,g=schlick-ggx-direct,denom=max-ndotv-ndotl,"
       "ndotv=saturate,fresnel=schlick,f90=one,diffuse=lambert-lecture,split=lecture",
       "the lecture's code, line by line: GGX, Schlick-GGX, Schlick, 4 max(n.v, n.l), Lambert n.l",
       "shared/seed/pbr-direct-light-lecture.md"},
      {"ue4",
       "ndf=ggx,remap=squared,clamp=none,g=schlick-ggx-direct,denom=visibility,"
       "ndotv=abs-eps:1e-05,fresnel=schlick-sg,f90=one,diffuse=lambert,split=metalness",
       "Unreal Engine 4 (2013): GGX, Schlick-GGX k = (r+1)^2/8 as visibility, spherical-Gaussian Schlick, "
       "Lambert, |n.v| + 1e-5",
       "Karis 2013, \"Real Shading in Unreal Engine 4\", SIGGRAPH Physically Based Shading course notes"},
      {"filament",
       "ndf=ggx,remap=squared,clamp=perceptual:0.045,g=smith-correlated,denom=visibility,"
       "ndotv=clamp-min,fresnel=schlick,f90=from-f0,diffuse=lambert,split=metalness",
       "Filament's standard model, desktop: GGX, height-correlated Smith, Schlick with f90 from f0, Lambert, "
       "r >= 0.045, n.v >= 1e-4",
       "Guy & Agopian, \"Physically Based Rendering in Filament\" (google.github.io/filament/Filament.html)"},
      {"filament-mobile",
       "ndf=ggx-lagrange,remap=squared,clamp=perceptual:0.089,g=smith-correlated-fast,denom=visibility,"
       "ndotv=clamp-min,fresnel=schlick,f90=from-f0,diffuse=lambert,split=metalness",
       "Filament's standard model, mobile (fp16): GGX via |n x h|^2, Hammon's fast correlated Smith, Schlick "
       "with f90 from f0, Lambert, r >= 0.089",
       "Guy & Agopian, \"Physically Based Rendering in Filament\" (google.github.io/filament/Filament.html)",
       Precision::fp16},
      {"gltf",
       "ndf=ggx,remap=squared,clamp=none,g=smith-separable,denom=visibility,"
       "ndotv=saturate,fresnel=schlick,f90=one,diffuse=lambert,split=gltf",
       "glTF 2.0 metallic-roughness: GGX, separable Smith GGX visibility, Schlick, Lambert, "
       "dielectric/metal Fresnel mix",
       "The Khronos Group, glTF 2.0 Specification, Appendix B: BRDF Implementation"},
  };
  return list;
}

const Preset& findPreset(std::string_view name) {
  for (const Preset& p : presets())
    if (p.name == name) return p;
  std::string names;
  for (const Preset& p : presets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
  throw UserError("unknown preset '" + std::string(name) + "'; presets are: " + names);
}

VariantKey presetKey(std::string_view name) {
  VariantKey key = VariantKey::parse(findPreset(name).key);
  requireValid(key);
  return key;
}

}  // namespace brdfgen
