// The BRDF and light attenuation, as pure functions (no stage-specific inputs), so that shading.glsl and the
// tests' compute shaders (glsl/tests/shade_points.comp) run the same code. Needs shared/gpu_records.h.

const float kPi = 3.14159265358979;

// The material extensions' fields and terms are compiled in only where a drawn material has them (the includer's
// MATERIAL_SPECULAR, MATERIAL_CLEARCOAT; resources/material_features.h): without them this file is what it was.
#ifndef MATERIAL_SPECULAR
#define MATERIAL_SPECULAR 0
#endif
#ifndef MATERIAL_CLEARCOAT
#define MATERIAL_CLEARCOAT 0
#endif

struct BreachSurface {
    vec4 baseColor;  // linear RGBA: factor * texture
    vec3 normal;     // unit, on the side the viewer sees
    float metallic;
    float roughness; // perceptual; alpha = roughness^2
    vec3 emissive;   // linear radiance
    vec3 position;   // camera-relative world (eye at the origin)
    vec3 geometricNormal; // unit interpolated normal before normal mapping (shadow normal offset), as drawn
    float occlusion; // ambient occlusion, 1 + strength * (R - 1): scales the ambient only (MATERIAL_OCCLUSION_MAPS)
#if MATERIAL_SPECULAR
    vec3 specularF0;      // KHR_materials_specular/_ior: min(F0(ior) * specular colour, 1); 0.04 without them
    float specularWeight; // the dielectric lobe's strength (specularFactor x texture A); 1 without it
#endif
#if MATERIAL_CLEARCOAT
    float clearcoat;      // KHR_materials_clearcoat: the coat's weight (0: no coat)
    float clearcoatRoughness;
    vec3 clearcoatNormal; // unit, the coat's normal map on the geometric normal (or the geometric normal)
#endif
};

// Normal map without stored tangents: the cotangent frame from screen-space derivatives of position and UV
// (Schüler 2013). dpdx/dpdy/duvdx/duvdy are taken before any branch. mapN: the texel decoded to [-1, 1], xy
// already scaled by the material's normal scale. glTF's +Y points up the image, towards decreasing v.
vec3 breachPerturbNormal(vec3 n, vec3 dpdx, vec3 dpdy, vec2 duvdx, vec2 duvdy, vec3 mapN) {
    vec3 dp2perp = cross(dpdy, n), dp1perp = cross(n, dpdx);
    vec3 t = dp2perp * duvdx.x + dp1perp * duvdy.x;
    vec3 b = dp2perp * duvdx.y + dp1perp * duvdy.y;
    float len2 = max(dot(t, t), dot(b, b));
    if (!(len2 > 0.0)) return n; // no UV variation (degenerate mapping): keep the geometric normal
    float inv = inversesqrt(len2);
    vec3 p = mat3(t * inv, -b * inv, n) * mapN;
    float l = length(p);
    return l > 0.0 ? p / l : n;
}

struct BreachBrdf {
    vec3 diffuse; // (1 - metallic) * base
    vec3 f0;      // specular reflectance at normal incidence
    float alpha;
#if MATERIAL_SPECULAR
    float f90;      // at grazing incidence: the dielectric strength, mixed towards 1 by metallic
    vec3 f0Diffuse; // the F0 whose Fresnel the diffuse gives up: the dielectric F0's largest channel (grey)
#endif
};

BreachBrdf breachBrdf(BreachSurface s) {
    BreachBrdf b;
    b.diffuse = s.baseColor.rgb * (1.0 - s.metallic);
#if MATERIAL_SPECULAR
    // KHR_materials_specular: dielectric F0 = min(F0(ior) * colour, 1) * strength, F90 = strength; mixed with the
    // metal's (base colour, 1) by metallic, which makes the specular lobe exactly the spec's mix of the two BRDFs.
    // The diffuse keeps 1 - strength * max(Fresnel) of a dielectric (the spec's energy split): a grey F0 of that
    // largest channel. At 0.04 and strength 1 every term is the metallic-roughness model's, bit for bit.
    vec3 d0 = s.specularF0 * s.specularWeight;
    b.f0 = mix(d0, s.baseColor.rgb, s.metallic);
    b.f0Diffuse = mix(vec3(max(d0.r, max(d0.g, d0.b))), s.baseColor.rgb, s.metallic);
    b.f90 = s.specularWeight + (1.0 - s.specularWeight) * s.metallic;
#else
    b.f0 = mix(vec3(0.04), s.baseColor.rgb, s.metallic);
#endif
    float r = clamp(s.roughness, 0.045, 1.0); // below it GGX highlights alias to single pixels
    b.alpha = r * r;
    return b;
}

// Outgoing radiance for irradiance E arriving from unit direction l (towards the light).
vec3 breachDirect(BreachBrdf b, vec3 n, vec3 v, vec3 l, vec3 E) {
    float ndl = dot(n, l);
    if (ndl <= 0.0) return vec3(0.0);
    float ndv = max(dot(n, v), 1e-4);
    vec3 h = normalize(l + v);
    float ndh = max(dot(n, h), 0.0), vdh = max(dot(v, h), 0.0);
    float a2 = b.alpha * b.alpha;
    float d = ndh * ndh * (a2 - 1.0) + 1.0;
    float D = a2 / (kPi * d * d);
    float gv = ndl * sqrt(ndv * ndv * (1.0 - a2) + a2);
    float gl = ndv * sqrt(ndl * ndl * (1.0 - a2) + a2);
    float V = 0.5 / max(gv + gl, 1e-7);
#if MATERIAL_SPECULAR
    float fw = pow(1.0 - vdh, 5.0);
    vec3 F = b.f0 + (b.f90 - b.f0) * fw;
    vec3 Fd = b.f0Diffuse + (b.f90 - b.f0Diffuse) * fw;
    vec3 spec = D * V * F;
    vec3 diff = (1.0 - Fd) * b.diffuse / kPi;
#else
    vec3 F = b.f0 + (1.0 - b.f0) * pow(1.0 - vdh, 5.0);
    vec3 spec = D * V * F;
    vec3 diff = (1.0 - F) * b.diffuse / kPi;
#endif
    return (diff + spec) * E * ndl;
}

// Uniform ambient radiance La: Lambert gives diffuse * La; specular through Karis' analytic environment BRDF.
vec3 breachAmbient(BreachBrdf b, float roughness, float ndv, vec3 La) {
    const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
    const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
    vec4 r = clamp(roughness, 0.045, 1.0) * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * ndv)) * r.x + r.y;
    vec2 ab = vec2(-1.04, 1.04) * a004 + r.zw;
#if MATERIAL_SPECULAR
    return La * (b.diffuse + b.f0 * ab.x + b.f90 * ab.y);
#else
    return La * (b.diffuse + b.f0 * ab.x + ab.y);
#endif
}

// KHR_lights_punctual: I / d^2, windowed smoothly to 0 at the range (every record has a finite one), times the
// spot cone's smooth step. Returns the irradiance at the surface and l.
// lightPos: the light's position in the same space as p.
vec3 breachLightIrradiance(LightRecord L, vec3 lightPos, vec3 p, out vec3 l) {
    vec3 toLight = lightPos - p;
    float d2 = dot(toLight, toLight);
    float range = L.positionRange.w;
    l = toLight * inversesqrt(max(d2, 1e-12));
    if (d2 >= range * range) return vec3(0.0);
    float q = d2 / (range * range);
    float window = clamp(1.0 - q * q, 0.0, 1.0);
    float att = window * window / max(d2, 1e-4);
    float cone = clamp(dot(L.directionSpotOffset.xyz, -l) * L.colorSpotScale.w + L.directionSpotOffset.w, 0.0, 1.0);
    return L.colorSpotScale.rgb * (att * cone * cone);
}

