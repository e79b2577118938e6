// Clean-room test include for brdfgen (issue 11), written for these tests: what the Khronos glTF
// Sample Viewer computes for one punctual light of unit intensity, metallic-roughness material
// without extensions (specularWeight 1), as read from KhronosGroup/glTF-Sample-Viewer at commit
// 00536c7d42e3c8f5be5823f4ae2376085ed9dea6:
//   source/Renderer/shaders/brdf.glsl  F_Schlick = f0 + (f90 - f0) pow(clamp(1 - v.h, 0, 1), 5),
//       f90 = 1; V_GGX = 0.5 / (GGXV + GGXL) where GGXV + GGXL > 0, else 0 (height-correlated
//       Smith, GGXV = n.l sqrt(n.v^2 (1 - a2) + a2)); D_GGX = a2 / (pi f^2), f = n.h^2 (a2 - 1)
//       + 1; BRDF_lambertian = (1 - F) c_diff / pi; BRDF_specularGGX = F V D
//   source/Renderer/shaders/pbr.frag   the punctual loop: clampedDot for n.l, n.v, n.h, v.h; a
//       light counts where n.l > 0 or n.v > 0; colour = n.l (diffuse + specular)
//   material_info.glsl                 alphaRoughness = roughness^2 (no minimum), c_diff =
//       mix(baseColor, 0, metallic), f0 = mix(0.04, baseColor, metallic) (the caller's f0 here)
// This is the viewer, not the glTF 2.0 specification's Appendix B, which uses the separable
// Smith G (brdfgen preset gltf). The formulas, constants and order of operations are the
// viewer's; the code is not.
// Expected: brdfgen preset gltf-viewer.
const float brdf_kPi = 3.141592653589793;

float brdf_visibility(float nl, float nv, float alpha)
{
    float a2 = alpha * alpha;
    float towardView = nl * sqrt(nv * nv * (1.0 - a2) + a2);
    float towardLight = nv * sqrt(nl * nl * (1.0 - a2) + a2);
    float sum = towardView + towardLight;
    if (sum > 0.0)
        return 0.5 / sum;
    return 0.0;
}

vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)
{
    float alpha = clamp(roughness, 0.0, 1.0);
    alpha = alpha * alpha;
    vec3 h = normalize(l + v);
    float nl = clamp(dot(n, l), 0.0, 1.0);
    float nv = clamp(dot(n, v), 0.0, 1.0);
    float nh = clamp(dot(n, h), 0.0, 1.0);
    float vh = clamp(dot(v, h), 0.0, 1.0);
    vec3 color = vec3(0.0);
    if (nl > 0.0 || nv > 0.0)
    {
        vec3 fresnel = f0 + (vec3(1.0) - f0) * pow(clamp(1.0 - vh, 0.0, 1.0), 5.0);
        float a2 = alpha * alpha;
        float f = (nh * nh) * (a2 - 1.0) + 1.0;
        float distribution = a2 / (brdf_kPi * f * f);
        vec3 specular = fresnel * brdf_visibility(nl, nv, alpha) * distribution;
        vec3 diffuseColor = mix(albedo, vec3(0.0), metalness);
        vec3 diffuse = (vec3(1.0) - fresnel) * (diffuseColor / brdf_kPi);
        color = nl * (diffuse + specular);
    }
    return color;
}
