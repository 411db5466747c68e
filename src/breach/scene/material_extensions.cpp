#include "breach/scene/material_extensions.h"

namespace breach {

bool MaterialExtensions::operator==(const MaterialExtensions& o) const {
    return unlit == o.unlit && ior == o.ior && specular == o.specular && specularColor == o.specularColor &&
           specularTexture == o.specularTexture && specularColorTexture == o.specularColorTexture &&
           clearcoat == o.clearcoat && clearcoatRoughness == o.clearcoatRoughness &&
           clearcoatTexture == o.clearcoatTexture && clearcoatRoughnessTexture == o.clearcoatRoughnessTexture &&
           clearcoatNormalTexture == o.clearcoatNormalTexture && clearcoatNormalScale == o.clearcoatNormalScale;
}

float dielectricF0(float ior) {
    const double r = (double(ior) - 1.0) / (double(ior) + 1.0);
    return float(r * r);
}

} // namespace breach
