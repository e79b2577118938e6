// Clean-room test include for brdfgen (issue 11), written for these tests: what Filament's
// standard lit model computes for one punctual light of unit intensity, desktop build
// (FILAMENT_QUALITY_HIGH, no TARGET_MOBILE), as read from google/filament at commit
// 15bf5d21e0b26770e7a3fb7f2fee776fd7a6d12d:
//   shaders/src/surface_brdf.fs  D_GGX (k = roughness / (1 - NoH^2 + (NoH roughness)^2),
//                                capped at 453.5, D = k (k / pi)), V_SmithGGXCorrelated
//                                (0.5 / (lambdaV + lambdaL), no guard outside TARGET_MOBILE),
//                                fresnel() (f90 = saturate(dot(f0, 50 * 0.33)), Schlick with pow5
//                                at l.h), Fd_Lambert (1 / pi)
//   shading parameters           perceptual roughness >= 0.045 (MIN_PERCEPTUAL_ROUGHNESS),
//                                roughness = perceptual^2, NoV = max(n.v, 1e-4) (MIN_N_DOT_V),
//                                diffuse colour = baseColor (1 - metallic)
//   punctual light               (Fd + Fr) NoL
// The formulas, constants and order of operations are Filament's; the code is not.
// Expected: brdfgen preset filament-2024.
const float brdf_kPi = 3.14159265359;

float brdf_fifth(float x)
{
    float sq = x * x;
    return sq * sq * x;
}

vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)
{
    float perceptual = clamp(roughness, 0.045, 1.0);
    float alpha = perceptual * perceptual;
    vec3 h = normalize(v + l);
    float cosV = max(dot(n, v), 1e-4);
    float cosL = clamp(dot(n, l), 0.0, 1.0);
    float cosH = clamp(dot(n, h), 0.0, 1.0);
    float cosLH = clamp(dot(l, h), 0.0, 1.0);

    // distribution: k capped so that k * (k / pi) stays below the fp16 maximum
    float sinH2 = 1.0 - cosH * cosH;
    float t = cosH * alpha;
    float k = min(alpha / (sinH2 + t * t), 453.5);
    float distribution = k * (k * (1.0 / brdf_kPi));

    // height-correlated Smith visibility
    float alpha2 = alpha * alpha;
    float viewPart = cosL * sqrt((cosV - alpha2 * cosV) * cosV + alpha2);
    float lightPart = cosV * sqrt((cosL - alpha2 * cosL) * cosL + alpha2);
    float visibility = 0.5 / (viewPart + lightPart);

    // Schlick with the grazing reflectance taken from f0
    float grazing = clamp(dot(f0, vec3(50.0 * 0.33)), 0.0, 1.0);
    vec3 fresnel = f0 + (grazing - f0) * brdf_fifth(1.0 - cosLH);

    vec3 specular = (distribution * visibility) * fresnel;
    vec3 diffuse = albedo * (1.0 - metalness) * (1.0 / brdf_kPi);
    return (diffuse + specular) * cosL;
}
