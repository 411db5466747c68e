// KHR_texture_transform in the fragment stages of both renderers: a texture slot's UV and its gradients through
// the slot's 2x3 map (rows r0, r1: uv' = (dot(r0.xy, uv) + r0.z, dot(r1.xy, uv) + r1.z)). The gradients take the
// linear part only, so the mip level and a normal map's tangent frame follow the transformed coordinates.
struct SlotUv {
    vec2 uv;
    vec2 dx;
    vec2 dy;
};

SlotUv breachSlotUv(vec4 r0, vec4 r1, vec2 uv, vec2 dx, vec2 dy) {
    mat2 linear = mat2(r0.x, r1.x, r0.y, r1.y); // columns
    SlotUv s;
    s.uv = linear * uv + vec2(r0.z, r1.z);
    s.dx = linear * dx;
    s.dy = linear * dy;
    return s;
}
