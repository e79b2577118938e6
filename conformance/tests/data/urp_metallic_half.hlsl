// Clean-room test include for brdfgen, written for these tests: the metallic workflow's split
// as Unity's Universal Render Pipeline writes it in half precision (Unity-Technologies/Graphics,
// Packages/com.unity.render-pipelines.universal/ShaderLibrary/BRDF.hlsl: kDielectricSpec and
// OneMinusReflectivityMetallic) under a Lambert lobe; no preset's function (the test is of the
// compile). glslang 12 crashes on line 17 (the constant folding of the macro's half4(...).a
// with 16-bit types); the code is valid HLSL, which DXC compiles. Expected: check names line 17
// and the macro kDielectricSpec.
#ifndef URP_METALLIC_HALF_INCLUDED
#define URP_METALLIC_HALF_INCLUDED

#define kDielectricSpec half4(0.04, 0.04, 0.04, 1.0 - 0.04)

static const half brdf_kPi = (half)3.14159265359;

half OneMinusReflectivityMetallic(half metallic)
{
    half oneMinusDielectricSpec = kDielectricSpec.a;
    return oneMinusDielectricSpec - metallic * oneMinusDielectricSpec;
}

half3 brdf_direct(half3 n, half3 v, half3 l, half3 albedo, half roughness, half metalness, half3 f0)
{
    half NdotL = (half)saturate((float)dot(n, l));
    half3 diffuse = albedo * (OneMinusReflectivityMetallic(metalness) * NdotL / brdf_kPi);
    return diffuse + f0 * (half)0.0;
}

#endif
