// Clean-room test include for brdfgen, written for these tests: what Unity URP's Lit computes on
// mobile (REAL_IS_HALF: half is 16-bit) for one light of unit colour and attenuation, as read from
// Unity-Technologies/Graphics com.unity.render-pipelines.universal/ShaderLibrary/BRDF.hlsl, commit
// 1157b383c6f7825265016fe09a3650f322251545: as unity_urp.hlsl, in half, with DirectBRDFSpecular's
// fp16 guard: term = clamp(term - HALF_MIN, 0, 1000). URP keeps h, n.h and d in float; the rest is
// half, as here (d d max(0.1, LoH^2) normalizationTerm is float, the quotient rounded to half).
// The formulas, constants and order of operations are URP's; the code is not.
// Expected: brdfgen preset unity-urp-mobile (fp16).
static const half brdf_kHalfMin = 6.103515625e-5h;
static const half brdf_kHalfMinSqrt = 0.0078125h;
static const half brdf_kOneMinusDielectricSpec = 0.96h;
static const half brdf_kDielectricSpec = 0.04h;

half3 brdf_direct(half3 n, half3 v, half3 l, half3 albedo, half roughness, half metalness, half3 f0)
{
    half oneMinusReflectivity = brdf_kOneMinusDielectricSpec - metalness * brdf_kOneMinusDielectricSpec;
    half3 diffuseColor = albedo * oneMinusReflectivity;
    half3 specularColor = half3(brdf_kDielectricSpec, brdf_kDielectricSpec, brdf_kDielectricSpec) +
                          (albedo - half3(brdf_kDielectricSpec, brdf_kDielectricSpec, brdf_kDielectricSpec)) * metalness;

    half perceptual2 = roughness * roughness;
    half alpha = perceptual2 > brdf_kHalfMinSqrt ? perceptual2 : brdf_kHalfMinSqrt;
    half alphaSq = alpha * alpha;
    half alpha2 = alphaSq > brdf_kHalfMin ? alphaSq : brdf_kHalfMin;
    half normalization = alpha * 4.0h + 2.0h;
    half alpha2MinusOne = alpha2 - 1.0h;

    float3 hf = (float3)l + (float3)v;
    hf = hf * rsqrt(max(1.175494351e-38, dot(hf, hf)));
    float noh = saturate(dot((float3)n, hf));
    half loh = (half)saturate(dot((float3)l, hf));
    float d = noh * noh * (float)alpha2MinusOne + 1.00001;
    half loh2 = loh * loh;
    half lohFloor = loh2 > 0.1h ? loh2 : 0.1h;
    half term = (half)((float)alpha2 / ((d * d) * (float)lohFloor * (float)normalization));
    term = term - brdf_kHalfMin;
    term = term < 0.0h ? 0.0h : (term > 1000.0h ? 1000.0h : term);

    half ndl = n.x * l.x + n.y * l.y + n.z * l.z;
    half ndotl = ndl < 0.0h ? 0.0h : (ndl > 1.0h ? 1.0h : ndl);
    return (diffuseColor + specularColor * term) * ndotl;
}
