// Clean-room test include for brdfgen, written for these tests: what Bevy's StandardMaterial
// computes for one directional light of unit illuminance (reflectance 0.5, specular tint white, no
// transmission, the default build without the dfg_lut feature), as read from bevyengine/bevy
// crates/bevy_pbr/src/render/, commit 4805ca792c3e94eef07afd6fa9a2712f388c9a67 (pbr_lighting and
// pbr_functions), in WGSL as Bevy writes it (bevy.glsl is the same computation in GLSL):
//   perceptualRoughnessToRoughness: clamp(p, 0.089, 1)^2; NdotV = max(n.v, 0.0001); NdotL, NdotH,
//       LdotH saturated; F0 = mix(0.16 reflectance^2, base, metallic); diffuse_color = base (1 - metallic)
//   D_GGX: k = roughness / (1 - NoH^2 + (NoH roughness)^2), k k (1 / PI)
//   V_SmithGGXCorrelated: a2 = roughness^2, lambdaV = NoL sqrt((NoV - a2 NoV) NoV + a2), lambdaL
//       likewise, 0.5 / (lambdaV + lambdaL)
//   fresnel: f90 = saturate(dot(f0, vec3(50 * 0.33))), f0 + (f90 - f0) pow(1 - LoH, 5)
//   Fd_Burley(roughness (alpha), NoV, NoL, LoH): f90 = 0.5 + 2 roughness LoH^2, (1 + (f90 - 1)
//       pow(1 - NoL, 5)) (1 + (f90 - 1) pow(1 - NoV, 5)) (1 / PI)
//   F_AB(perceptual roughness, unclamped; NdotV): r = p c0 + c1, c0 = (-1, -0.0275, -0.572, 0.022),
//       c1 = (1, 0.0425, 1.04, -0.04); a004 = min(r.x^2, exp2(-9.28 NdotV)) r.x + r.y;
//       max((-1.04, 1.04) a004 + r.zw, 0.00005)
//   specular_multiscatter: (D V) F (1 + F0 (1 / (F_ab.x + F_ab.y) - 1)); directional light:
//       (diffuse + specular) NdotL; PI 3.141592653589793
// The formulas, constants and order of operations are Bevy's; the code is not. It derives F0 from
// the base colour and metallic and ignores f0.
// Expected: brdfgen preset bevy.
const brdf_kPi: f32 = 3.141592653589793;

fn brdf_fab(perceptual: f32, nv: f32) -> vec2f {
    let c0 = vec4f(-1.0, -0.0275, -0.572, 0.022);
    let c1 = vec4f(1.0, 0.0425, 1.04, -0.04);
    let r = perceptual * c0 + c1;
    let a004 = min(r.x * r.x, exp2(-9.28 * nv)) * r.x + r.y;
    return max(vec2f(-1.04, 1.04) * a004 + r.zw, vec2f(0.00005));
}

fn brdf_schlickScalar(f0: f32, f90: f32, u: f32) -> f32 {
    return f0 + (f90 - f0) * pow(1.0 - u, 5.0);
}

fn brdf_direct(n: vec3f, v: vec3f, l: vec3f, albedo: vec3f, roughness: f32, metalness: f32, f0: vec3f) -> vec3f {
    let reflectance = 0.5;
    let baseF0 = mix(vec3f(0.16 * reflectance * reflectance), albedo, metalness);
    let diffuseColor = albedo * (1.0 - metalness);
    let clamped = clamp(roughness, 0.089, 1.0);
    let alpha = clamped * clamped;

    let h = normalize(l + v);
    let nv = max(dot(n, v), 0.0001);
    let nl = saturate(dot(n, l));
    let nh = saturate(dot(n, h));
    let lh = saturate(dot(l, h));

    let oneMinusNh2 = 1.0 - nh * nh;
    let an = nh * alpha;
    let k = alpha / (oneMinusNh2 + an * an);
    let dist = k * k * (1.0 / brdf_kPi);

    let a2 = alpha * alpha;
    let lambdaV = nl * sqrt((nv - a2 * nv) * nv + a2);
    let lambdaL = nv * sqrt((nl - a2 * nl) * nl + a2);
    let vis = 0.5 / (lambdaV + lambdaL);

    let f90 = saturate(dot(baseF0, vec3f(50.0 * 0.33)));
    let fres = baseF0 + (f90 - baseF0) * pow(1.0 - lh, 5.0);

    let fab = brdf_fab(roughness, nv);
    var specular = (dist * vis) * fres;
    specular *= 1.0 + baseF0 * (1.0 / (fab.x + fab.y) - 1.0);

    let fd90 = 0.5 + 2.0 * alpha * lh * lh;
    let diffuse = brdf_schlickScalar(1.0, fd90, nl) * brdf_schlickScalar(1.0, fd90, nv) * (1.0 / brdf_kPi);
    return (diffuseColor * diffuse + specular) * nl;
}
