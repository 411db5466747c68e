// The glTF material extensions on a BreachSurface, shared by both renderers' fragment stages (which sample the
// textures their own way and pass the texels in) and by shading.glsl (the clearcoat layer). Needs brdf.glsl.

// Every surface starts with the extensions' defaults: a material without one shades as the metallic-roughness model.
void breachSurfaceLayerDefaults(inout BreachSurface s) {
#if MATERIAL_SPECULAR
    s.specularF0 = vec3(0.04);
    s.specularWeight = 1.0;
#endif
#if MATERIAL_CLEARCOAT
    s.clearcoat = 0.0;
    s.clearcoatRoughness = 0.0;
    s.clearcoatNormal = s.geometricNormal;
#endif
}

#if MATERIAL_SPECULAR
// params: MaterialExtRecord.specular (rgb F0(ior) x colour factor, w strength); strength: specularTexture's A,
// color: specularColorTexture's RGB (decoded from sRGB), 1 without them. The clamp is the spec's, before the strength.
void breachApplySpecular(inout BreachSurface s, vec4 params, float strength, vec3 color) {
    s.specularF0 = min(params.rgb * color, vec3(1.0));
    s.specularWeight = params.w * strength;
}
#endif

#if MATERIAL_CLEARCOAT
// params: MaterialExtRecord.clearcoat (x weight, y roughness, z normal scale); weight: clearcoatTexture's R,
// roughness: clearcoatRoughnessTexture's G, 1 without them; normal: the coat's normal (the geometric one without a map).
void breachApplyClearcoat(inout BreachSurface s, vec4 params, float weight, float roughness, vec3 normal) {
    s.clearcoat = params.x * weight;
    s.clearcoatRoughness = params.y * roughness;
    s.clearcoatNormal = normal;
}

// The coat's lobe: GGX with a dielectric F0 of 0.04 (IOR 1.5) and nothing under it.
BreachBrdf breachCoatBrdf(float roughness) {
    BreachBrdf b;
    b.diffuse = vec3(0.0);
    b.f0 = vec3(0.04);
    float r = clamp(roughness, 0.045, 1.0);
    b.alpha = r * r;
#if MATERIAL_SPECULAR
    b.f90 = 1.0;
    b.f0Diffuse = b.f0;
#endif
    return b;
}

// KHR_materials_clearcoat's layering: the base (emission included) under the coat loses what the coat's Fresnel at
// the view angle reflects, weighted by the coat; the coat's own light adds, weighted the same.
vec3 breachCoatLayer(vec3 base, vec3 coat, float weight, float ndv) {
    float fc = 0.04 + 0.96 * pow(1.0 - ndv, 5.0);
    return base * (1.0 - weight * fc) + weight * coat;
}
#endif
