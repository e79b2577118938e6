// Clean-room test include for brdfgen, written for these tests: Unity's Universal Render
// Pipeline zero-initializes its BRDFData struct with (BRDFData)0 (Unity-Technologies/Graphics,
// Packages/com.unity.render-pipelines.universal/ShaderLibrary/BRDF.hlsl, InitializeBRDFData),
// here in half precision under a Lambert lobe; no preset's function (the test is of the compile).
// glslang 12 with 16-bit types cannot convert the int 0 to the struct's half members (line 18).
// Expected: check names line 18 with the hint about building a 16-bit struct from 0.
#ifndef URP_BRDFDATA_HALF_INCLUDED
#define URP_BRDFDATA_HALF_INCLUDED

struct BRDFData
{
    half3 diffuse;
    half oneMinusReflectivity;
};

half3 brdf_direct(half3 n, half3 v, half3 l, half3 albedo, half roughness, half metalness, half3 f0)
{
    BRDFData brdfData = (BRDFData)0;
    brdfData.oneMinusReflectivity = (half)0.96 - metalness * (half)0.96;
    brdfData.diffuse = albedo * brdfData.oneMinusReflectivity;
    half NdotL = (half)saturate((float)dot(n, l));
    return brdfData.diffuse * (NdotL / (half)3.14159265359) + f0 * (half)0.0;
}

#endif
