// Clean-room test include for brdfgen (issue 11), written for these tests: what Filament's
// standard lit model computes for one punctual light of unit intensity under TARGET_MOBILE at
// FILAMENT_QUALITY_MEDIUM, as read from google/filament at commit
// 15bf5d21e0b26770e7a3fb7f2fee776fd7a6d12d:
//   shaders/src/surface_brdf.fs  D_GGX with 1 - NoH^2 as |n x h|^2 (Lagrange's identity, the
//                                TARGET_MOBILE branch), k capped at 453.5, D = k (k / pi);
//                                V_SmithGGXCorrelated_Fast = PREVENT_DIV0(0.5, mix(2 NoL NoV,
//                                NoL + NoV, roughness), 0.0000077), PREVENT_DIV0(n, d, m) being
//                                n / max(d, m) under TARGET_MOBILE; fresnel() (f90 from f0 above
//                                FILAMENT_QUALITY_LOW); Fd_Lambert
//   shading parameters           perceptual roughness >= 0.089 (MIN_PERCEPTUAL_ROUGHNESS under
//                                TARGET_MOBILE), NoV = max(n.v, 1e-4)
// Filament evaluates this in mediump; the qualifiers are left out here (the test judges the
// fp32 include). The formulas, constants and order of operations are Filament's; the code is not.
// Expected: brdfgen preset filament-mobile-2024.
const float brdf_kPi = 3.14159265359;

float brdf_fifth(float x)
{
    float sq = x * x;
    return sq * sq * x;
}

vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)
{
    float perceptual = clamp(roughness, 0.089, 1.0);
    float alpha = perceptual * perceptual;
    vec3 h = normalize(v + l);
    float cosV = max(dot(n, v), 1e-4);
    float cosL = clamp(dot(n, l), 0.0, 1.0);
    float cosH = clamp(dot(n, h), 0.0, 1.0);
    float cosLH = clamp(dot(l, h), 0.0, 1.0);

    vec3 nxh = cross(n, h);
    float t = cosH * alpha;
    float k = min(alpha / (dot(nxh, nxh) + t * t), 453.5);
    float distribution = k * (k * (1.0 / brdf_kPi));

    float hammon = mix(2.0 * cosL * cosV, cosL + cosV, alpha);
    float visibility = 0.5 / max(hammon, 0.0000077);

    float grazing = clamp(dot(f0, vec3(50.0 * 0.33)), 0.0, 1.0);
    vec3 fresnel = f0 + (grazing - f0) * brdf_fifth(1.0 - cosLH);

    vec3 specular = (distribution * visibility) * fresnel;
    vec3 diffuse = albedo * (1.0 - metalness) * (1.0 / brdf_kPi);
    return (diffuse + specular) * cosL;
}
