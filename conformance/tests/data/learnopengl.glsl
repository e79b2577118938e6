// Clean-room test include for brdfgen, written for these tests: what LearnOpenGL's PBR chapter
// computes for one light of unit radiance, as read from JoeyDeVries/LearnOpenGL
// src/6.pbr/1.1.lighting/1.1.pbr.fs, commit 0d538f002d7d985e4845bfd83545756e5f2942bb:
//   DistributionGGX: a = roughness^2, a2 = a^2, d = NdotH^2 (a2 - 1) + 1, a2 / (PI d d), NdotH = max(n.h, 0)
//   GeometrySchlickGGX: k = (roughness + 1)^2 / 8, x / (x (1 - k) + k); GeometrySmith: G1(n.l) G1(n.v),
//       the dots max(., 0)
//   fresnelSchlick: F0 + (1 - F0) pow(clamp(1 - cos, 0, 1), 5) at cos = clamp(h.v, 0, 1)
//   the light loop: F0 = mix(0.04, albedo, metallic); specular = (NDF G F) / (4 NdotV NdotL + 0.0001);
//       kD = (1 - F) (1 - metallic); Lo += (kD albedo / PI + specular) radiance NdotL
//   PI = 3.14159265359
// The formulas, constants and order of operations are LearnOpenGL's; the code is not. It derives
// F0 from albedo and metalness and ignores f0 (identify switches to workflow inputs).
// Expected: brdfgen preset learnopengl.
const float brdf_kPi = 3.14159265359;

float brdf_distribution(float nh, float rough)
{
    float a = rough * rough;
    float a2 = a * a;
    float q = nh * nh * (a2 - 1.0) + 1.0;
    return a2 / (brdf_kPi * q * q);
}

float brdf_g1(float x, float rough)
{
    float rp1 = rough + 1.0;
    float k = (rp1 * rp1) / 8.0;
    return x / (x * (1.0 - k) + k);
}

vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)
{
    vec3 baseF0 = mix(vec3(0.04), albedo, metalness);
    vec3 h = normalize(v + l);
    float nv = max(dot(n, v), 0.0);
    float nl = max(dot(n, l), 0.0);
    float nh = max(dot(n, h), 0.0);
    float cosTheta = clamp(dot(h, v), 0.0, 1.0);

    float ndf = brdf_distribution(nh, roughness);
    float geo = brdf_g1(nl, roughness) * brdf_g1(nv, roughness);
    vec3 fres = baseF0 + (1.0 - baseF0) * pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);

    vec3 spec = (ndf * geo * fres) / (4.0 * nv * nl + 0.0001);
    vec3 kd = (vec3(1.0) - fres) * (1.0 - metalness);
    return (kd * albedo / brdf_kPi + spec) * nl;
}
