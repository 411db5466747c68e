// Renderer by CLI name.
#pragma once

#include "breach/render/capabilities.h"
#include "breach/render/renderer.h"

#include <memory>
#include <string>

namespace breach {

// One of rendererTable()'s names (render/capabilities.h); nullptr + why for an unknown name. The options' parse and
// name functions (parseCullMode, drawPathName, ...) are render/renderer_types.h's.
std::unique_ptr<Renderer> makeRenderer(const std::string& name, std::string& why);

} // namespace breach
