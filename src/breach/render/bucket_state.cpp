// Pipeline state per bucket.
#include "breach/render/bucket_state.h"

namespace breach {

GLenum primitiveMode(Topology t) {
    switch (t) {
    case Topology::Lines: return GL_LINES;
    case Topology::Points: return GL_POINTS;
    default: return GL_TRIANGLES;
    }
}

GLenum primitiveMode(Bucket b) { return primitiveMode(bucketTopology(b)); }

void beginBlendState(gl::StateScope& s, Bucket b) {
    if (b != Bucket::Blend) return;
    s.enable(GL_BLEND, true);
    s.blendEquation(GL_FUNC_ADD);
    s.blendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    s.depthMask(false);
}

void beginBucket(gl::StateScope& s, Bucket b) {
    s.enable(GL_CULL_FACE, !(isDoubleSided(b) || b == Bucket::Blend));
    beginBlendState(s, b);
}

void endBucket(gl::StateScope& s, Bucket b) {
    if (b != Bucket::Blend) return;
    s.enable(GL_BLEND, false);
    s.depthMask(true);
}

} // namespace breach
