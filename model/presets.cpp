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
      // Engines' current code, formulas and constants read from their public sources
      // (docs/variants.md, "Presets"; clean-room includes in conformance/tests/data/).
      {"filament-2024",
       "ndf=ggx,remap=squared,clamp=perceptual:0.045,g=smith-correlated,denom=visibility,"
       "ndotv=clamp-min,fresnel=schlick,f90=from-f0,diffuse=lambert,split=metalness,dclamp=max:65464.3273898023",
       "Filament's standard model as its current shaders compute it, desktop: D_GGX with k = min(k, 453.5) "
       "(D <= 453.5^2 / pi), height-correlated Smith, Schlick with f90 from f0, Lambert, r >= 0.045, n.v >= 1e-4",
       "google/filament shaders/src/surface_brdf.fs (D_GGX, V_SmithGGXCorrelated, fresnel), "
       "commit 15bf5d21e0b26770e7a3fb7f2fee776fd7a6d12d"},
      {"filament-mobile-2024",
       "ndf=ggx-lagrange,remap=squared,clamp=perceptual:0.089,g=smith-correlated-fast,denom=visibility,"
       "ndotv=clamp-min,fresnel=schlick,f90=from-f0,diffuse=lambert,split=metalness,dclamp=max:65464.3273898023,"
       "vclamp=eps:7.7e-06",
       "Filament's standard model under TARGET_MOBILE, current shaders: D_GGX via |n x h|^2 with k <= 453.5, "
       "Hammon's fast Smith with PREVENT_DIV0(0.5, ..., 0.0000077), Schlick with f90 from f0, Lambert, r >= 0.089",
       "google/filament shaders/src/surface_brdf.fs (D_GGX, V_SmithGGXCorrelated_Fast), "
       "commit 15bf5d21e0b26770e7a3fb7f2fee776fd7a6d12d",
       Precision::fp16},
      {"three",
       "ndf=ggx,remap=squared,clamp=perceptual:0.0525,g=smith-correlated,denom=visibility,"
       "ndotv=saturate,fresnel=schlick-sg,f90=one,diffuse=lambert,split=metalness,vclamp=eps:1e-06",
       "three.js MeshStandardMaterial, direct light: D_GGX, V_GGX_SmithCorrelated = 0.5 / max(gv + gl, 1e-6), "
       "spherical-Gaussian Schlick, Lambert times (1 - metalness), r >= 0.0525",
       "mrdoob/three.js src/renderers/shaders/ShaderChunk/lights_physical_pars_fragment.glsl.js (BRDF_GGX, "
       "RE_Direct_Physical), bsdfs.glsl.js (F_Schlick, BRDF_Lambert), common.glsl.js (EPSILON 1e-6), "
       "lights_physical_fragment.glsl.js (roughness >= 0.0525); the single-scattering BRDF_GGX releases"},
      {"gltf-viewer",
       "ndf=ggx,remap=squared,clamp=none,g=smith-correlated,denom=visibility,"
       "ndotv=saturate,fresnel=schlick,f90=one,diffuse=lambert,split=lecture",
       "Khronos glTF Sample Viewer: D_GGX, height-correlated V_GGX (0 where GGXV + GGXL = 0), Schlick, "
       "Lambert weighted by (1 - F) (1 - metallic), no roughness clamp",
       "KhronosGroup/glTF-Sample-Viewer source/Renderer/shaders/brdf.glsl (V_GGX, D_GGX, BRDF_lambertian, "
       "BRDF_specularGGX), commit 00536c7d42e3c8f5be5823f4ae2376085ed9dea6, and its pbr.frag punctual loop"},
      // The engines most people ship on, formulas and constants read from their public sources
      // (docs/variants.md, "Presets"; clean-room includes in conformance/tests/data/). Only BRDF
      // maths: a light's specular multiplier, G-buffer packing, area-light roughening and baked
      // lookup tables stay out.
      {"learnopengl",
       "ndf=ggx,remap=squared,clamp=none,g=schlick-ggx-direct,denom=add-eps:1e-04,"
       "ndotv=saturate,fresnel=schlick,f90=one,diffuse=lambert,split=lecture",
       "LearnOpenGL's PBR chapter: GGX, Schlick-GGX k = (r+1)^2/8, Schlick, D G F / (4 n.v n.l + 0.0001), "
       "Lambert weighted by (1 - F) (1 - metallic), no roughness clamp",
       "JoeyDeVries/LearnOpenGL src/6.pbr/1.1.lighting/1.1.pbr.fs, commit 0d538f002d7d985e4845bfd83545756e5f2942bb"},
      {"unity-urp",
       "ndf=ggx-urp,remap=squared,clamp=perceptual:0.08838834764831845,g=urp,denom=visibility,"
       "ndotv=saturate,fresnel=constant,f90=one,diffuse=lambert-lecture,split=reflectivity",
       "Unity URP's Lit, direct light: the minimalist Cook-Torrance a2 / (d^2 max(0.1, (l.h)^2) (4 alpha + 2)) "
       "times f0, d = (n.h)^2 (a2 - 1) + 1.00001, diffuse albedo (0.96 - 0.96 metallic), alpha >= 2^-7, "
       "no 1/pi on either lobe (Unity's light units)",
       "Unity-Technologies/Graphics com.unity.render-pipelines.universal/ShaderLibrary/BRDF.hlsl "
       "(DirectBRDFSpecular, InitializeBRDFData), commit 1157b383c6f7825265016fe09a3650f322251545; "
       "Lighting.hlsl (LightingPhysicallyBased); Zioma 2015, \"Optimizing PBR for Mobile\""},
      {"unity-urp-mobile",
       "ndf=ggx-urp,remap=squared,clamp=perceptual:0.08838834764831845,g=urp,denom=urp-mobile:1000,"
       "ndotv=saturate,fresnel=constant,f90=one,diffuse=lambert-lecture,split=reflectivity",
       "Unity URP's Lit on mobile (half): unity-urp with the specular term (D V - HALF_MIN) clamped to [0, 1000]",
       "Unity-Technologies/Graphics com.unity.render-pipelines.universal/ShaderLibrary/BRDF.hlsl "
       "(DirectBRDFSpecular under REAL_IS_HALF), commit 1157b383c6f7825265016fe09a3650f322251545",
       Precision::fp16},
      {"godot",
       "ndf=ggx,remap=squared,clamp=none,g=smith-correlated-fast,denom=visibility,"
       "ndotv=clamp-min,fresnel=schlick,f90=from-f0-metallic,diffuse=burley,split=metalness",
       "Godot 4's forward renderer: D_GGX, Hammon's V_GGX 0.5 / mix(2 n.l n.v, n.l + n.v, alpha), Schlick at l.h "
       "with f90 = clamp(16.5 (f0.r + f0.g + f0.b), metallic, 1), Burley diffuse times (1 - metallic), n.v >= 1e-4",
       "godotengine/godot servers/rendering/renderer_rd/shaders/scene_forward_lights_inc.glsl (light_compute, "
       "D_GGX, V_GGX, SchlickFresnel), commit 8bae2a49c6fb4ac65abbe9d0b5265fcb06e8b1d7; scene_forward_clustered.glsl"},
      {"bevy",
       "ndf=ggx,remap=squared,clamp=perceptual:0.089,g=smith-correlated,denom=visibility,"
       "ndotv=clamp-min,fresnel=schlick,f90=from-f0,diffuse=burley-alpha,split=metalness,multiscatter=analytic",
       "Bevy's StandardMaterial: D_GGX, height-correlated Smith, Schlick with f90 from f0, Burley on alpha, "
       "base (1 - metallic), r >= 0.089, n.v >= 1e-4, and the specular multiscatter compensation with Karis's "
       "analytic F_ab",
       "bevyengine/bevy crates/bevy_pbr/src/render/pbr_lighting.wgsl and pbr_functions.wgsl (D_GGX, "
       "V_SmithGGXCorrelated, fresnel, Fd_Burley, F_AB, specular_multiscatter), commit "
       "4805ca792c3e94eef07afd6fa9a2712f388c9a67"},
      {"babylon",
       "ndf=ggx,remap=squared-eps:5e-04,clamp=none,g=smith-correlated,denom=visibility,"
       "ndotv=abs-eps:1e-07,fresnel=schlick,f90=one,diffuse=lambert,split=reflectivity,ndotl=saturate-eps:1e-07",
       "Babylon.js PBRMaterial, direct light: alpha = r^2 + 0.0005, GGX, height-correlated Smith, Schlick, "
       "|n.v| + 1e-7, n.l >= 1e-7, Lambert times (0.96 - 0.96 metallic)",
       "BabylonJS/Babylon.js packages/dev/core/src/Shaders/ShadersInclude/pbrBRDFFunctions.fx, "
       "commit 19943bb03908f8e6f1c5f07e072b38c3b96681fc; pbrHelperFunctions.fx, pbrDirectLightingFunctions.fx, "
       "pbrBlockReflectivity.fx"},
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
