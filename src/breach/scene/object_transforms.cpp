// Transform records: SSE2 conversion (x86-64's baseline, so no dispatch) with a scalar fallback elsewhere.
#include "breach/scene/object_transforms.h"

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define BREACH_TRANSFORMS_SSE2 1
#endif

namespace breach {

namespace {
bool finiteBits(float v) {
    uint32_t b;
    std::memcpy(&b, &v, 4);
    return (b & 0x7f800000u) != 0x7f800000u;
}

float roundToFloat(double v) {
    // IEEE round to nearest, with out-of-range values made +-Inf explicitly (a C++ conversion of them is undefined).
    if (std::isnan(v)) return std::numeric_limits<float>::quiet_NaN();
    if (std::abs(v) > double(FLT_MAX)) {
        // Above FLT_MAX but below FLT_MAX + half an ulp rounds down to FLT_MAX; from there up it is Inf.
        const double halfway = double(FLT_MAX) + std::ldexp(1.0, 127 - 24);
        const float big = std::abs(v) < halfway ? FLT_MAX : std::numeric_limits<float>::infinity();
        return v < 0 ? -big : big;
    }
    return float(v);
}

} // namespace

AffineTransform makeAffine(const glm::dmat4& m) {
    AffineTransform a;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) a.linear[c][r] = roundToFloat(m[c][r]);
    a.translation = glm::dvec3(m[3]);
    return a;
}

glm::dmat4 toMat4(const AffineTransform& a) {
    glm::dmat4 m(glm::dmat3(a.linear));
    m[3] = glm::dvec4(a.translation, 1.0);
    return m;
}

size_t packTransformsScalar(const AffineTransform* world, size_t count, const glm::dvec3& anchor, float* out,
                            uint8_t* finite) {
    size_t bad = 0;
    for (size_t i = 0; i < count; ++i) {
        const AffineTransform& m = world[i];
        float* r = out + i * kTransformFloats;
        bool ok = true;
        for (int row = 0; row < 3; ++row) {
            for (int c = 0; c < 3; ++c) r[row * 4 + c] = m.linear[c][row];
            r[row * 4 + 3] = roundToFloat(m.translation[row] - anchor[row]);
            for (int c = 0; c < 4; ++c) ok = ok && finiteBits(r[row * 4 + c]);
        }
        if (!ok) std::memset(r, 0, kTransformBytes);
        finite[i] = ok ? 1 : 0;
        bad += ok ? 0 : 1;
    }
    return bad;
}

#if BREACH_TRANSFORMS_SSE2
size_t packTransforms(const AffineTransform* world, size_t count, const glm::dvec3& anchor, float* out,
                      uint8_t* finite, TransformStores stores) {
    const bool aligned = (reinterpret_cast<uintptr_t>(out) & 15u) == 0;
    const bool streaming = aligned && stores == TransformStores::Streaming;
    const __m128d axy = _mm_set_pd(anchor.y, anchor.x), az0 = _mm_set_pd(0.0, anchor.z);
    const __m128i exponent = _mm_set1_epi32(0x7f800000);
    size_t bad = 0;
    static_assert(offsetof(AffineTransform, translation) == 0 && offsetof(AffineTransform, linear) == 24 &&
                      offsetof(AffineTransform, unused) == 60,
                  "the loads below: translation at byte 0, linear columns at 24, 36, 48 (16 bytes each)");
    for (size_t i = 0; i < count; ++i) {
        const auto* base = reinterpret_cast<const unsigned char*>(world + i);
        const double* t = reinterpret_cast<const double*>(base);
        const float* l = reinterpret_cast<const float*>(base + 24);
        // The linear columns as stored (each load takes one more float: the next column's x, or the pad), the
        // translation made relative to the anchor in double, then rounded once.
        __m128 c0 = _mm_loadu_ps(l + 0);
        __m128 c1 = _mm_loadu_ps(l + 3);
        __m128 c2 = _mm_loadu_ps(l + 6);
        __m128 c3 = _mm_movelh_ps(_mm_cvtpd_ps(_mm_sub_pd(_mm_loadu_pd(t), axy)),
                                  _mm_cvtpd_ps(_mm_sub_sd(_mm_load_sd(t + 2), az0)));
        _MM_TRANSPOSE4_PS(c0, c1, c2, c3); // now the rows; c3, the last row, is the loads' extra lanes (not written)
        __m128i inf = _mm_or_si128(
            _mm_or_si128(_mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(c0), exponent), exponent),
                         _mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(c1), exponent), exponent)),
            _mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(c2), exponent), exponent));
        const bool ok = _mm_movemask_epi8(inf) == 0;
        if (!ok) c0 = c1 = c2 = _mm_setzero_ps();
        float* r = out + i * kTransformFloats;
        if (streaming) {
            _mm_stream_ps(r, c0);
            _mm_stream_ps(r + 4, c1);
            _mm_stream_ps(r + 8, c2);
        } else if (aligned) {
            _mm_store_ps(r, c0);
            _mm_store_ps(r + 4, c1);
            _mm_store_ps(r + 8, c2);
        } else {
            _mm_storeu_ps(r, c0);
            _mm_storeu_ps(r + 4, c1);
            _mm_storeu_ps(r + 8, c2);
        }
        finite[i] = ok ? 1 : 0;
        bad += ok ? 0 : 1;
    }
    if (streaming) _mm_sfence(); // streaming stores are weakly ordered: visible before the caller issues the copy
    return bad;
}
#else
size_t packTransforms(const AffineTransform* world, size_t count, const glm::dvec3& anchor, float* out,
                      uint8_t* finite, TransformStores) {
    return packTransformsScalar(world, count, anchor, out, finite);
}
#endif

} // namespace breach
