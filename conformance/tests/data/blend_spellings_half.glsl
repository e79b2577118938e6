// Test include for brdfgen (issue 28), written for these tests: the filament preset's function in
// half precision (GL_EXT_shader_explicit_arithmetic_types_float16), with its blends spelled the
// ways engines spell them. BLEND_SPELLING (defined by the test before this file) picks one:
//   0  the split as c * (1 - m)                 (the preset's own spelling)
//   1  the split as c - c * m
//   2  the split as mix(c, 0, m)
//   3  the lobe blend mix(dielectric, metal, m)
//   4  the lobe blend A + (B - A) * m
//   5  the lobe blend A * (1 - m) + B * m
//   6  the specular product as (D * F) * V
//   7  the specular product as D * (V * F)
// with c the Lambert lobe n.l / pi, A = c * albedo + specular (a dielectric), B = specular (a
// metal). Each is the preset's function in exact arithmetic; in fp16 they round apart near
// metalness 1 (x + (y - x) a, one lowering of mix, loses 2^-11 / (1 - a) relative).
// Expected: `check --preset filament --include` passes each (IncludeTrust.EachBlendSpellingPassesInFp16).
#ifndef BLEND_SPELLING
#define BLEND_SPELLING 0
#endif

#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require

const float16_t kPi = 3.14159265358979hf;

float16_t distributionGGX(float16_t NoH, float16_t a2)
{
    float16_t d = NoH * NoH * (a2 - 1.0hf) + 1.0hf;
    return a2 / (kPi * d * d);
}

float16_t visibilitySmithGGXCorrelated(float16_t NoV, float16_t NoL, float16_t a2)
{
    float16_t lambdaV = NoL * sqrt(NoV * NoV * (1.0hf - a2) + a2);
    float16_t lambdaL = NoV * sqrt(NoL * NoL * (1.0hf - a2) + a2);
    return 0.5hf / (lambdaV + lambdaL);
}

f16vec3 fresnelSchlick(float16_t VoH, f16vec3 f0)
{
    float16_t f90 = clamp(dot(f0, f16vec3(50.0hf * 0.33hf)), 0.0hf, 1.0hf);
    return f0 + (f90 - f0) * pow(1.0hf - VoH, 5.0hf);
}

f16vec3 brdf_direct(f16vec3 n, f16vec3 v, f16vec3 l, f16vec3 albedo, float16_t roughness, float16_t metalness,
                    f16vec3 f0)
{
    f16vec3 h = normalize(v + l);
    float16_t NoH = clamp(dot(n, h), 0.0hf, 1.0hf);
    float16_t NoL = clamp(dot(n, l), 0.0hf, 1.0hf);
    float16_t VoH = clamp(dot(v, h), 0.0hf, 1.0hf);
    float16_t NoV = max(dot(n, v), 1e-4hf);
    float16_t perceptual = max(roughness, 0.045hf);
    float16_t alpha = perceptual * perceptual;
    float16_t a2 = alpha * alpha;

    float16_t D = distributionGGX(NoH, a2);
    float16_t V = visibilitySmithGGXCorrelated(NoV, NoL, a2);
    f16vec3 F = fresnelSchlick(VoH, f0);
#if BLEND_SPELLING == 6
    f16vec3 specular = (D * F) * V * NoL;
#elif BLEND_SPELLING == 7
    f16vec3 specular = D * (V * F) * NoL;
#else
    f16vec3 specular = (D * V) * F * NoL;
#endif

    float16_t lambert = NoL / kPi;
#if BLEND_SPELLING == 1
    float16_t diffuse = lambert - lambert * metalness;
#elif BLEND_SPELLING == 2
    float16_t diffuse = mix(lambert, 0.0hf, metalness);
#else
    float16_t diffuse = lambert * (1.0hf - metalness);
#endif

#if BLEND_SPELLING == 3
    return mix(lambert * albedo + specular, specular, metalness);
#elif BLEND_SPELLING == 4
    f16vec3 dielectric = lambert * albedo + specular;
    return dielectric + (specular - dielectric) * metalness;
#elif BLEND_SPELLING == 5
    f16vec3 dielectric = lambert * albedo + specular;
    return dielectric * (1.0hf - metalness) + specular * metalness;
#else
    return diffuse * albedo + specular;
#endif
}
