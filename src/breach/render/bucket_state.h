// Pipeline state of a bucket around its draws: the one description of face culling, blending and depth writes per
// bucket that both renderers apply (the direct renderer sets face culling per object, from its material).
#pragma once

#include "breach/gl/state_scope.h"
#include "breach/scene/buckets.h"

namespace breach {

// The primitive mode bucket b's draws use: GL_TRIANGLES, GL_LINES (1 pixel wide: GL's default width, never
// changed) or GL_POINTS (1 pixel: GL's default size, gl_PointSize never written).
GLenum primitiveMode(Bucket b);
GLenum primitiveMode(Topology t);

// Blending and depth writes of bucket b (blended: source-over, premultiplied-alpha-safe, no depth writes).
void beginBlendState(gl::StateScope& s, Bucket b);
// Face culling (off for double-sided and blended buckets: indirect.frag handles a blended face's side), then the
// blend state above.
void beginBucket(gl::StateScope& s, Bucket b);
// Puts blending and depth writes back after a bucket's draws.
void endBucket(gl::StateScope& s, Bucket b);

} // namespace breach
