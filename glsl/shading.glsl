// Surface shading shared by every renderer, so that direct and indirect draw the same image.
// Lambert with base colour (factor * texture), ambient, one directional light; debug views on the same path.

vec3 breachObjectColor(uint id) {
    uint h = id * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    return vec3(float(h & 255u), float((h >> 8) & 255u), float((h >> 16) & 255u)) / 255.0;
}

// Narkowicz's ACES fit: keeps lit white surfaces from clipping to flat white.
vec3 breachToneMap(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// baseColor: linear, factor * texture. N: interpolated normal (not yet normalised). Returns linear RGBA.
vec4 breachShade(vec4 baseColor, vec3 N, vec2 uv, uint flags, uint objectId) {
    vec3 n = normalize(N);
    if ((flags & kMaterialDoubleSided) != 0u && !gl_FrontFacing) n = -n;
    uint debugView = view.params.x;
    if (debugView == kDebugNormals) return vec4(n * 0.5 + 0.5, 1.0);
    if (debugView == kDebugBaseColor) return vec4(baseColor.rgb, 1.0);
    if (debugView == kDebugDepth) return vec4(vec3(pow(gl_FragCoord.z, 0.25)), 1.0);
    if (debugView == kDebugObjectId) return vec4(breachObjectColor(objectId), 1.0);
    if (debugView == kDebugUv) return vec4(fract(uv), 0.0, 1.0);
    float ndl = max(dot(n, -frame.sunDirection.xyz), 0.0);
    vec3 c = baseColor.rgb * (frame.ambient.rgb + frame.sunRadiance.rgb * ndl);
    return vec4(breachToneMap(c), baseColor.a);
}
