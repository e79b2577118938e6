// Clean-room test include for brdfgen, written for these tests: what Babylon.js's PBRMaterial (metallic
// workflow, defaults) computes for one punctual light of unit intensity, direct light only: the
// energy-conservation factor and the diffuse's environment-reflectance weight read a baked BRDF
// lookup texture and are left out (they are not this include's maths); as read from BabylonJS/Babylon.js
// packages/dev/core/src/Shaders/ShadersInclude/, pbrBRDFFunctions.fx commit
// 19943bb03908f8e6f1c5f07e072b38c3b96681fc, pbrHelperFunctions.fx, pbrDirectLightingFunctions.fx,
// pbrBlockReflectivity.fx:
//   roughness = 1 - saturate(1 - roughness); alphaG = roughness^2 + 0.0005 (kMinimumVariance);
//   NdotV = |n.v| + 1e-7 (absEps); VdotH = saturate(v.h); NdotL = clamp(n.l, 1e-7, 1) (saturateEps)
//   D: a2 = alphaG^2, d = NdotH^2 (a2 - 1) + 1, a2 / (PI d d), NdotH = clamp(n.h, 1e-7, 1)
//   V (height-correlated): GGXV = NdotL sqrt(NdotV (NdotV - a2 NdotV) + a2), GGXL likewise, 0.5 / (GGXV + GGXL)
//   F: R0 + (R90 - R0) pow5(1 - VdotH), pow5(x) = (x x)(x x) x; R0 = mix(0.04, base, metallic), R90 = 1
//   diffuse (Lambert; the default EON at zero diffuse roughness is Lambert within 1e-7): NdotL / PI,
//   times surfaceAlbedo = base (1 - 0.04) (1 - metallic) (LEGACY_SPECULAR_ENERGY_CONSERVATION)
//   spec = F D V NdotL; PI 3.1415926535897932384626433832795
// The formulas, constants and order of operations are Babylon's; the code is not. It derives F0 from
// the base colour and metallic and ignores f0.
// Expected: brdfgen preset babylon (for lights above the surface: Babylon floors n.l at 1e-7).
const float brdf_kPi = 3.1415926535897932384626433832795;

float brdf_pow5(float x)
{
    float x2 = x * x;
    return x2 * x2 * x;
}

vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)
{
    float microSurface = clamp(1.0 - roughness, 0.0, 1.0);
    float rough = 1.0 - microSurface;
    float alphaG = rough * rough + 0.0005;
    vec3 r0 = mix(vec3(0.04), albedo, metalness);
    vec3 surfaceAlbedo = albedo * (1.0 - 0.04) * (1.0 - metalness);

    float nv = abs(dot(n, v)) + 1e-7;
    vec3 h = normalize(v + l);
    float vh = clamp(dot(v, h), 0.0, 1.0);
    float nl = clamp(dot(n, l), 1e-7, 1.0);
    float nh = clamp(dot(n, h), 1e-7, 1.0);

    float a2 = alphaG * alphaG;
    float d = nh * nh * (a2 - 1.0) + 1.0;
    float dist = a2 / (brdf_kPi * d * d);
    float ggxv = nl * sqrt(nv * (nv - a2 * nv) + a2);
    float ggxl = nv * sqrt(nl * (nl - a2 * nl) + a2);
    float vis = 0.5 / (ggxv + ggxl);
    vec3 fres = r0 + (vec3(1.0) - r0) * brdf_pow5(1.0 - vh);

    vec3 spec = fres * dist * vis * nl;
    vec3 diffuse = vec3(nl / brdf_kPi) * surfaceAlbedo;
    return diffuse + spec;
}
