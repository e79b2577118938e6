// Clean-room test include for brdfgen, written for these tests: what Godot 4's forward renderer
// computes for one punctual light of unit colour and attenuation (light_specular, a light's
// multiplier on the specular lobe, left at 1: it is not BRDF maths), as read from godotengine/godot
// servers/rendering/renderer_rd/shaders/, commit 8bae2a49c6fb4ac65abbe9d0b5265fcb06e8b1d7:
//   scene_forward_lights_inc.glsl light_compute: cNdotL = max(n.l, 0), cNdotV = max(n.v, 1e-4),
//       cNdotH = clamp(n.h, 0, 1), cLdotH = clamp(l.h, 0, 1) (the light-size term A = 0);
//       Burley (the default diffuse mode): FD90_minus_1 = 2 cLdotH^2 roughness - 0.5,
//       FdV = 1 + FD90_minus_1 SchlickFresnel(cNdotV), FdL likewise, (1 / M_PI) FdV FdL cNdotL;
//       specular only if roughness > 0: alpha = roughness^2, D_GGX k = alpha / (1 - c^2 + (c alpha)^2),
//       k k (1 / M_PI); V_GGX = 0.5 / mix(2 cNdotL cNdotV, cNdotL + cNdotV, alpha);
//       f90 = clamp(dot(f0, vec3(50 * 0.33)), metallic, 1), F = f0 + (f90 - f0) SchlickFresnel(cLdotH);
//       cNdotL D F G
//   SchlickFresnel(u): m = 1 - u, m^2 m^2 m; M_PI 3.14159265359
//   scene_forward_clustered.glsl: f0 = mix(vec3(0.16 specular^2), albedo, metallic), specular 0.5;
//       diffuse_light *= albedo, then *= 1 - metallic (the diffuse block skipped when metallic >= 1)
// The formulas, constants and order of operations are Godot's; the code is not. It derives F0 from
// albedo and metallic and ignores f0.
// Expected: brdfgen preset godot.
const float brdf_kPi = 3.14159265359;

float brdf_schlickWeight(float u)
{
    float m = 1.0 - u;
    float m2 = m * m;
    return m2 * m2 * m;
}

vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)
{
    float specularParam = 0.5;
    float dielectric = 0.16 * specularParam * specularParam;
    vec3 baseF0 = mix(vec3(dielectric), albedo, vec3(metalness));

    float nl = min(dot(n, l), 1.0);
    float cnl = max(nl, 0.0);
    float cnv = max(dot(n, v), 1e-4);
    vec3 h = normalize(v + l);
    float cnh = clamp(dot(n, h), 0.0, 1.0);
    float clh = clamp(dot(l, h), 0.0, 1.0);

    vec3 diffuseLight = vec3(0.0);
    if (metalness < 1.0) {
        float fd90m1 = 2.0 * clh * clh * roughness - 0.5;
        float fdv = 1.0 + fd90m1 * brdf_schlickWeight(cnv);
        float fdl = 1.0 + fd90m1 * brdf_schlickWeight(cnl);
        diffuseLight = vec3((1.0 / brdf_kPi) * fdv * fdl * cnl);
    }

    vec3 specularLight = vec3(0.0);
    if (roughness > 0.0) {
        float alpha = roughness * roughness;
        float a = cnh * alpha;
        float k = alpha / (1.0 - cnh * cnh + a * a);
        float dist = k * k * (1.0 / brdf_kPi);
        float vis = 0.5 / mix(2.0 * cnl * cnv, cnl + cnv, alpha);
        float lh5 = brdf_schlickWeight(clh);
        float f90 = clamp(dot(baseF0, vec3(50.0 * 0.33)), metalness, 1.0);
        vec3 fres = baseF0 + (f90 - baseF0) * lh5;
        specularLight = cnl * dist * fres * vis;
    }

    diffuseLight *= albedo;
    diffuseLight *= 1.0 - metalness;
    return diffuseLight + specularLight;
}
