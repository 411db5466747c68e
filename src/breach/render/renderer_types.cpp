// The options' command-line names: one table per enum, read by its parse, name and choices functions.
#include "breach/render/renderer_types.h"

#include "breach/platform/task_pool.h"

#include <cstddef>

namespace breach {

namespace {

template <class E>
struct Named {
    const char* name;
    E value;
};

template <class E, size_t N>
bool parseNamed(const Named<E> (&table)[N], const std::string& s, E& out) {
    for (const Named<E>& n : table)
        if (s == n.name) {
            out = n.value;
            return true;
        }
    return false;
}

template <class E, size_t N>
const char* nameOf(const Named<E> (&table)[N], E value) {
    for (const Named<E>& n : table)
        if (n.value == value) return n.name;
    return table[0].name;
}

// "a, b or c".
template <class E, size_t N>
std::string choicesOf(const Named<E> (&table)[N]) {
    std::string s;
    for (size_t i = 0; i < N; ++i) s += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].name);
    return s;
}

const Named<CullMode> kCullModes[] = {
    {"none", CullMode::None}, {"frustum", CullMode::Frustum}, {"occlusion", CullMode::Occlusion}};
const Named<DrawPath> kDrawPaths[] = {
    {"auto", DrawPath::Auto}, {"mdic", DrawPath::Mdic}, {"mdi", DrawPath::Mdi}, {"baseinstance", DrawPath::BaseInstance}};
const Named<DebugView> kDebugViews[] = {
    {"none", DebugView::None},   {"normals", DebugView::Normals},   {"basecolor", DebugView::BaseColor},
    {"depth", DebugView::Depth}, {"objectid", DebugView::ObjectId}, {"uv", DebugView::Uv},
    {"light-tiles", DebugView::LightTiles}, {"shadow-atlas", DebugView::ShadowAtlas}};
const Named<VertexFormatChoice> kVertexFormats[] = {
    {"packed", VertexFormatChoice::Packed}, {"float32", VertexFormatChoice::Float32}};
const Named<TextureChoice> kTextures[] = {
    {"auto", TextureChoice::Auto}, {"arrays", TextureChoice::Arrays}, {"bindless", TextureChoice::Bindless}};
const Named<VertexFetch> kVertexFetches[] = {
    {"auto", VertexFetch::Auto}, {"pull", VertexFetch::Pull}, {"attributes", VertexFetch::Attributes}};

} // namespace

bool parseCullMode(const std::string& s, CullMode& out) { return parseNamed(kCullModes, s, out); }
const char* cullModeName(CullMode c) { return nameOf(kCullModes, c); }
std::string cullModeChoices() { return choicesOf(kCullModes); }

bool parseDrawPath(const std::string& s, DrawPath& out) { return parseNamed(kDrawPaths, s, out); }
const char* drawPathName(DrawPath p) { return nameOf(kDrawPaths, p); }
std::string drawPathChoices() { return choicesOf(kDrawPaths); }

bool parseDebugView(const std::string& name, DebugView& out) { return parseNamed(kDebugViews, name, out); }
const char* debugViewName(DebugView v) { return nameOf(kDebugViews, v); }
std::string debugViewChoices() { return choicesOf(kDebugViews); }

bool parseVertexFormatChoice(const std::string& s, VertexFormatChoice& out) { return parseNamed(kVertexFormats, s, out); }
const char* vertexFormatChoiceName(VertexFormatChoice f) { return nameOf(kVertexFormats, f); }
std::string vertexFormatChoices() { return choicesOf(kVertexFormats); }

bool parseTextureChoice(const std::string& s, TextureChoice& out) { return parseNamed(kTextures, s, out); }
const char* textureChoiceName(TextureChoice t) { return nameOf(kTextures, t); }
std::string textureChoices() { return choicesOf(kTextures); }

bool parseVertexFetch(const std::string& s, VertexFetch& out) { return parseNamed(kVertexFetches, s, out); }
const char* vertexFetchName(VertexFetch f) { return nameOf(kVertexFetches, f); }
std::string vertexFetchChoices() { return choicesOf(kVertexFetches); }

int64_t lingerNs(const RenderOptions& options) {
    return options.workerLingerUs > 0 ? options.workerLingerUs * 1000 : 0;
}

} // namespace breach
