#include "breach/render/pass.h"

namespace breach {

const char* passName(Pass p) {
    switch (p) {
    case Pass::Cull: return "cull";
    case Pass::Shadows: return "shadows";
    case Pass::Depth: return "depth";
    case Pass::Hiz: return "hiz";
    case Pass::LateCull: return "cull-late";
    case Pass::LateDepth: return "depth-late";
    case Pass::Lights: return "lights";
    case Pass::Draw: return "draw";
    case Pass::LateDraw: return "draw-late";
    case Pass::Blended: return "blend";
    case Pass::Overlay: return "overlay";
    }
    return "?";
}

} // namespace breach
