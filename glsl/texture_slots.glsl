// A material's texture slots as the fragment stages of both renderers see them (TextureSlot order: base colour,
// metallic-roughness, normal, emissive, occlusion): each slot's kMaterial* flag, and the slots a mesh cannot
// sample because it lacks the texture coordinate set they name.
uint breachSlotFlag(uint k) {
    if (k == 0u) return kMaterialTextured;
    if (k == 1u) return kMaterialHasMetalRough;
    if (k == 2u) return kMaterialHasNormalMap;
    if (k == 3u) return kMaterialHasEmissiveMap;
    return kMaterialHasOcclusion;
}

// The flags of the slots in `slots` (bit k: slot k).
uint breachSlotFlags(uint slots) {
    uint f = 0u;
    for (uint k = 0u; k < 5u; ++k)
        if (((slots >> k) & 1u) != 0u) f |= breachSlotFlag(k);
    return f;
}

// The slots that name a set the mesh lacks. uvFormats: ObjectInfo.uvFormat (bits 0-7 TEXCOORD_0's format, 8-15
// TEXCOORD_1's); sets: MaterialRecord.flags.y (bit k: slot k samples TEXCOORD_1).
uint breachSlotsWithoutUvs(uint uvFormats, uint sets) {
    uint missing = 0u;
    if ((uvFormats & 0xFFu) == kUvNone) missing |= ~sets & 31u;
    if (((uvFormats >> 8u) & 0xFFu) == kUvNone) missing |= sets;
    return missing;
}
