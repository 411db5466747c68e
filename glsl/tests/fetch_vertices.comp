#version 450 core
// Test-only (tests/gl/test_mesh_pool.cpp): decodes the vertices of one pool mesh through fetchVertex and writes the
// float bits, 8 words per vertex (position, normal, uv) at the vertex's pool index, so the CPU can compare them with
// its own decode. One dispatch per mesh.
#include "vertex_fetch.glsl"

layout(local_size_x = kScatterGroupSize) in;
layout(std430, binding = kMeshBinding) readonly buffer Meshes { MeshRecord meshes[]; };
layout(std430, binding = kTestOutputBinding) writeonly buffer Decoded { uint decodedWords[]; };
layout(location = kLocTestCount) uniform uint u_vertexCount; // of the mesh
layout(location = kLocTestMesh) uniform uint u_mesh;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_vertexCount) return;
    MeshRecord m = meshes[u_mesh];
    uint vertex = m.range.z + i;
    PulledVertex v = fetchVertex(vertex, m);
    uint o = vertex * 8u;
    decodedWords[o + 0u] = floatBitsToUint(v.position.x);
    decodedWords[o + 1u] = floatBitsToUint(v.position.y);
    decodedWords[o + 2u] = floatBitsToUint(v.position.z);
    decodedWords[o + 3u] = floatBitsToUint(v.normal.x);
    decodedWords[o + 4u] = floatBitsToUint(v.normal.y);
    decodedWords[o + 5u] = floatBitsToUint(v.normal.z);
    decodedWords[o + 6u] = floatBitsToUint(v.uv.x);
    decodedWords[o + 7u] = floatBitsToUint(v.uv.y);
}
