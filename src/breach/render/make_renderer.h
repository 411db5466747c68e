// Renderer by CLI name.
#pragma once

#include "breach/render/renderer.h"

#include <memory>
#include <string>

namespace breach {

// "direct" | "indirect"; nullptr + why for an unknown name.
std::unique_ptr<Renderer> makeRenderer(const std::string& name, std::string& why);

bool parseCullMode(const std::string& s, CullMode& out);
bool parseDrawPath(const std::string& s, DrawPath& out);
const char* cullModeName(CullMode c);
const char* drawPathName(DrawPath p);
bool parseVertexFetch(const std::string& s, VertexFetch& out);
const char* vertexFetchName(VertexFetch f);

} // namespace breach
