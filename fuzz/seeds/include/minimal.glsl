#ifndef X
#define X
vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0) { return albedo; }
#endif
