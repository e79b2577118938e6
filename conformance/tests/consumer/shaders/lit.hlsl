// An engine's pixel shader using the generated scene include (its lights are folded in).
#include "scene.hlsl"

cbuffer Material : register(b0) {
  float3 albedo;
  float roughness;
  float3 f0;
  float metalness;
};

struct PSInput {
  float3 worldNormal : NORMAL;
  float3 toViewer : TEXCOORD0;
  float3 worldPos : TEXCOORD1;
};

float4 main(PSInput input) : SV_Target {
  float3 radiance = brdf_shade(normalize(input.worldNormal), normalize(input.toViewer), input.worldPos, albedo,
                               roughness, metalness, f0);
  return float4(radiance, 1.0);
}
