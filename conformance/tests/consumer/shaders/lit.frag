#version 450
// An engine's forward-lit fragment shader using the generated preset include.
#extension GL_GOOGLE_include_directive : require
#include "lecture.glsl"

layout(location = 0) in vec3 worldNormal;
layout(location = 1) in vec3 toViewer;
layout(location = 2) in vec3 toLight;
layout(location = 0) out vec4 color;
layout(set = 0, binding = 0) uniform Material {
  vec3 albedo;
  float roughness;
  vec3 f0;
  float metalness;
  vec3 lightRadiance;
} material;

void main() {
  vec3 radiance = brdf_direct(normalize(worldNormal), normalize(toViewer), normalize(toLight), material.albedo,
                              material.roughness, material.metalness, material.f0);
  color = vec4(radiance * material.lightRadiance, 1.0);
}
