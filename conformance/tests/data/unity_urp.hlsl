// Clean-room test include for brdfgen, written for these tests: what Unity URP's Lit computes for
// one light of unit colour and attenuation (desktop: half is float), as read from
// Unity-Technologies/Graphics com.unity.render-pipelines.universal/ShaderLibrary/, commit
// 1157b383c6f7825265016fe09a3650f322251545:
//   BRDF.hlsl InitializeBRDFData (metallic): oneMinusReflectivity = 0.96 - metallic 0.96 (kDielectricSpec.a
//       = 1 - 0.04), diffuse = albedo oneMinusReflectivity, specular = lerp(0.04, albedo, metallic);
//       roughness = max(perceptual^2, HALF_MIN_SQRT), roughness2 = max(roughness^2, HALF_MIN),
//       normalizationTerm = roughness 4 + 2, roughness2MinusOne = roughness2 - 1
//   BRDF.hlsl DirectBRDFSpecular: h = SafeNormalize(l + v), NoH = saturate(n.h), LoH = saturate(l.h),
//       d = NoH NoH roughness2MinusOne + 1.00001, roughness2 / ((d d) max(0.1, LoH^2) normalizationTerm)
//   Lighting.hlsl LightingPhysicallyBased: NdotL = saturate(n.l), (diffuse + specular term) NdotL
//   Macros.hlsl HALF_MIN 6.103515625e-5, HALF_MIN_SQRT 0.0078125; SafeNormalize x rsqrt(max(FLT_MIN, x.x))
// No 1/pi on either lobe (Unity's light units). The formulas, constants and order of operations are
// URP's; the code is not. It derives F0 from albedo and metallic and ignores f0.
// Expected: brdfgen preset unity-urp.
static const float brdf_kHalfMin = 6.103515625e-5;
static const float brdf_kHalfMinSqrt = 0.0078125;
static const float4 brdf_kDielectricSpec = float4(0.04, 0.04, 0.04, 1.0 - 0.04);

float3 brdf_safeNormalize(float3 x)
{
    return x * rsqrt(max(1.175494351e-38, dot(x, x)));
}

float3 brdf_direct(float3 n, float3 v, float3 l, float3 albedo, float roughness, float metalness, float3 f0)
{
    float oneMinusReflectivity = brdf_kDielectricSpec.a - metalness * brdf_kDielectricSpec.a;
    float3 diffuseColor = albedo * oneMinusReflectivity;
    float3 specularColor = lerp(brdf_kDielectricSpec.rgb, albedo, metalness);

    float alpha = max(roughness * roughness, brdf_kHalfMinSqrt);
    float alpha2 = max(alpha * alpha, brdf_kHalfMin);
    float normalization = alpha * 4.0 + 2.0;
    float alpha2MinusOne = alpha2 - 1.0;

    float3 h = brdf_safeNormalize(l + v);
    float noh = saturate(dot(n, h));
    float loh = saturate(dot(l, h));
    float d = noh * noh * alpha2MinusOne + 1.00001;
    float loh2 = loh * loh;
    float term = alpha2 / ((d * d) * max(0.1, loh2) * normalization);

    float ndotl = saturate(dot(n, l));
    return (diffuseColor + specularColor * term) * ndotl;
}
