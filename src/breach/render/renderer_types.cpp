// The options' command-line names: one table per enum, read by its parse, name and choices functions; and the
// join of names the messages and usage lines share.
#include "breach/render/renderer_types.h"

#include "breach/platform/task_pool.h"

#include <cstddef>

namespace breach {

std::string joinNames(const std::vector<std::string>& names, const char* between, const char* last) {
    std::string s;
    for (size_t i = 0; i < names.size(); ++i) s += (i == 0 ? "" : i + 1 == names.size() ? last : between) + names[i];
    return s;
}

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
    std::vector<std::string> names;
    for (const Named<E>& n : table) names.push_back(n.name);
    return joinNames(names, ", ", " or ");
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

// Every enum's three functions are the same three calls on its table: written once, here.
#define BREACH_NAMED_ENUM(E, table, parse, name, choices)                                                         \
    bool parse(const std::string& s, E& out) { return parseNamed(table, s, out); }                                 \
    const char* name(E value) { return nameOf(table, value); }                                                     \
    std::string choices() { return choicesOf(table); }

BREACH_NAMED_ENUM(CullMode, kCullModes, parseCullMode, cullModeName, cullModeChoices)
BREACH_NAMED_ENUM(DrawPath, kDrawPaths, parseDrawPath, drawPathName, drawPathChoices)
BREACH_NAMED_ENUM(DebugView, kDebugViews, parseDebugView, debugViewName, debugViewChoices)
BREACH_NAMED_ENUM(VertexFormatChoice, kVertexFormats, parseVertexFormatChoice, vertexFormatChoiceName, vertexFormatChoices)
BREACH_NAMED_ENUM(TextureChoice, kTextures, parseTextureChoice, textureChoiceName, textureChoices)
BREACH_NAMED_ENUM(VertexFetch, kVertexFetches, parseVertexFetch, vertexFetchName, vertexFetchChoices)

#undef BREACH_NAMED_ENUM

int64_t lingerNs(const RenderOptions& options) {
    return options.workerLingerUs > 0 ? options.workerLingerUs * 1000 : 0;
}

} // namespace breach
