// Clean-room test include for brdfgen (issue 11), written for these tests: what three.js's
// MeshStandardMaterial computes for one punctual light of unit intensity, in the releases whose
// RE_Direct_Physical adds irradiance * BRDF_GGX (single scattering; before BRDF_GGX_Multiscatter),
// as read from mrdoob/three.js src/renderers/shaders/ShaderChunk/:
//   lights_physical_pars_fragment.glsl.js  BRDF_GGX: alpha = roughness^2, saturated dots,
//       F_Schlick at v.h, V_GGX_SmithCorrelated = 0.5 / max(gv + gl, EPSILON), D_GGX =
//       RECIPROCAL_PI a2 / (n.h^2 (a2 - 1) + 1)^2, F (V D); RE_Direct_Physical: irradiance =
//       saturate(n.l) * colour, specular irradiance * BRDF_GGX, diffuse irradiance * BRDF_Lambert
//   bsdfs.glsl.js     F_Schlick = f0 (1 - fr) + f90 fr, fr = exp2((-5.55473 v.h - 6.98316) v.h);
//                     BRDF_Lambert = RECIPROCAL_PI * diffuseColor
//   common.glsl.js    EPSILON 1e-6, RECIPROCAL_PI 0.3183098861837907
//   lights_physical_fragment.glsl.js  diffuseColor = baseColor (1 - metalness), roughness =
//       max(roughness, 0.0525) (+ the geometry roughness of the normal's screen derivatives,
//       zero for a flat normal, left out), at most 1; specularF90 = 1
// The formulas, constants and order of operations are three.js's; the code is not.
// Expected: brdfgen preset three.
const float brdf_kInvPi = 0.3183098861837907;

vec3 brdf_direct(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metalness, vec3 f0)
{
    float rough = min(max(roughness, 0.0525), 1.0);
    float alpha = rough * rough;
    vec3 h = normalize(l + v);
    float nl = clamp(dot(n, l), 0.0, 1.0);
    float nv = clamp(dot(n, v), 0.0, 1.0);
    float nh = clamp(dot(n, h), 0.0, 1.0);
    float vh = clamp(dot(v, h), 0.0, 1.0);

    float weight = exp2((-5.55473 * vh - 6.98316) * vh);
    vec3 fresnel = f0 * (1.0 - weight) + 1.0 * weight;

    float alpha2 = alpha * alpha;
    float gv = nl * sqrt(alpha2 + (1.0 - alpha2) * (nv * nv));
    float gl = nv * sqrt(alpha2 + (1.0 - alpha2) * (nl * nl));
    float visibility = 0.5 / max(gv + gl, 1e-6);

    float q = (nh * nh) * (alpha2 - 1.0) + 1.0;
    float distribution = brdf_kInvPi * alpha2 / (q * q);

    vec3 specular = fresnel * (visibility * distribution);
    vec3 diffuse = brdf_kInvPi * (albedo * (1.0 - metalness));
    return nl * specular + nl * diffuse;
}
