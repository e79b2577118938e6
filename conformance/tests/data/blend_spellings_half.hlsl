// Test include for brdfgen (issue 28), written for these tests: the filament preset's function in
// 16-bit HLSL, with its blends spelled the ways engines spell them. BLEND_SPELLING (defined by the
// test before this file) picks one:
//   0  the split as c * (1 - m)                 (the preset's own spelling)
//   1  the split as c - c * m
//   2  the split as lerp(c, 0, m), lerp written out as x + (y - x) * a
//   3  the lobe blend lerp(dielectric, metal, m), likewise
//   4  the lobe blend A + (B - A) * m
//   5  the lobe blend A * (1 - m) + B * m
//   6  the specular product as (D * F) * V
//   7  the specular product as D * (V * F)
// with c the Lambert lobe n.l / pi, A = c * albedo + specular (a dielectric), B = specular (a
// metal). glslang's HLSL intrinsics take and return float, so the few this needs are written in
// half here (sqrt and pow through float, rounded back); lerp is one of them, in the lowering that
// cancels near metalness 1. Expected: `check --preset filament --include` passes each
// (IncludeTrust.EachBlendSpellingPassesInFp16).
#ifndef BLEND_SPELLING
#define BLEND_SPELLING 0
#endif

static const half kPi = 3.14159265358979h;

half max16(half a, half b) { return a > b ? a : b; }
half min16(half a, half b) { return a < b ? a : b; }
// saturate as D3D defines it, NaN to 0 (h is NaN where v + l rounds to 0)
half sat16(half x) { return min16(max16(x, 0.0h), 1.0h); }
half dot16(half3 a, half3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
half sqrt16(half x) { return (half)sqrt((float)x); }
half pow16(half x, half y) { return (half)pow((float)x, (float)y); }
half3 normalize16(half3 x) { return x / sqrt16(dot16(x, x)); }
half lerp16(half x, half y, half a) { return x + (y - x) * a; }
half3 lerp16(half3 x, half3 y, half a) { return x + (y - x) * a; }

half distributionGGX(half NoH, half a2)
{
    half d = NoH * NoH * (a2 - 1.0h) + 1.0h;
    return a2 / (kPi * d * d);
}

half visibilitySmithGGXCorrelated(half NoV, half NoL, half a2)
{
    half lambdaV = NoL * sqrt16(NoV * NoV * (1.0h - a2) + a2);
    half lambdaL = NoV * sqrt16(NoL * NoL * (1.0h - a2) + a2);
    return 0.5h / (lambdaV + lambdaL);
}

half3 fresnelSchlick(half VoH, half3 f0)
{
    half k = 50.0h * 0.33h;
    half f90 = sat16(dot16(f0, half3(k, k, k)));
    return f0 + (f90 - f0) * pow16(1.0h - VoH, 5.0h);
}

half3 brdf_direct(half3 n, half3 v, half3 l, half3 albedo, half roughness, half metalness, half3 f0)
{
    half3 h = normalize16(v + l);
    half NoH = sat16(dot16(n, h));
    half NoL = sat16(dot16(n, l));
    half VoH = sat16(dot16(v, h));
    half NoV = max16(dot16(n, v), 1e-4h);
    half perceptual = max16(roughness, 0.045h);
    half alpha = perceptual * perceptual;
    half a2 = alpha * alpha;

    half D = distributionGGX(NoH, a2);
    half V = visibilitySmithGGXCorrelated(NoV, NoL, a2);
    half3 F = fresnelSchlick(VoH, f0);
#if BLEND_SPELLING == 6
    half3 specular = (D * F) * V * NoL;
#elif BLEND_SPELLING == 7
    half3 specular = D * (V * F) * NoL;
#else
    half3 specular = (D * V) * F * NoL;
#endif

    half lambert = NoL / kPi;
#if BLEND_SPELLING == 1
    half diffuse = lambert - lambert * metalness;
#elif BLEND_SPELLING == 2
    half diffuse = lerp16(lambert, 0.0h, metalness);
#else
    half diffuse = lambert * (1.0h - metalness);
#endif

#if BLEND_SPELLING == 3
    return lerp16(lambert * albedo + specular, specular, metalness);
#elif BLEND_SPELLING == 4
    half3 dielectric = lambert * albedo + specular;
    return dielectric + (specular - dielectric) * metalness;
#elif BLEND_SPELLING == 5
    half3 dielectric = lambert * albedo + specular;
    return dielectric * (1.0h - metalness) + specular * metalness;
#else
    return diffuse * albedo + specular;
#endif
}
