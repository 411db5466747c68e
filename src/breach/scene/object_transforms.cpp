// Transform records: SSE2 conversion (x86-64's baseline, so no dispatch) with a scalar fallback elsewhere.
#include "breach/scene/object_transforms.h"

#include <cstring>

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
} // namespace

size_t packTransformsScalar(const glm::dmat4x3* world, size_t count, const glm::dvec3& anchor, float* out,
                            uint8_t* finite) {
    size_t bad = 0;
    for (size_t i = 0; i < count; ++i) {
        const glm::dmat4x3& m = world[i]; // m[column][row]
        float* r = out + i * kTransformFloats;
        bool ok = true;
        for (int row = 0; row < 3; ++row) {
            for (int c = 0; c < 3; ++c) r[row * 4 + c] = float(m[c][row]);
            r[row * 4 + 3] = float(m[3][row] - anchor[row]);
            for (int c = 0; c < 4; ++c) ok = ok && finiteBits(r[row * 4 + c]);
        }
        if (!ok) std::memset(r, 0, kTransformBytes);
        finite[i] = ok ? 1 : 0;
        bad += ok ? 0 : 1;
    }
    return bad;
}

#if BREACH_TRANSFORMS_SSE2
size_t packTransforms(const glm::dmat4x3* world, size_t count, const glm::dvec3& anchor, float* out, uint8_t* finite) {
    const bool aligned = (reinterpret_cast<uintptr_t>(out) & 15u) == 0;
    const __m128d axy = _mm_set_pd(anchor.y, anchor.x), az0 = _mm_set_pd(0.0, anchor.z);
    const __m128i exponent = _mm_set1_epi32(0x7f800000);
    size_t bad = 0;
    for (size_t i = 0; i < count; ++i) {
        const double* m = &world[i][0][0]; // 12 doubles, column-major: three linear columns, the translation
        // Columns as float4 (x, y, z, 0); column 3's xyz made relative to the anchor in double first.
        __m128 c0 = _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(m + 0)), _mm_cvtpd_ps(_mm_load_sd(m + 2)));
        __m128 c1 = _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(m + 3)), _mm_cvtpd_ps(_mm_load_sd(m + 5)));
        __m128 c2 = _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(m + 6)), _mm_cvtpd_ps(_mm_load_sd(m + 8)));
        __m128 c3 = _mm_movelh_ps(_mm_cvtpd_ps(_mm_sub_pd(_mm_loadu_pd(m + 9), axy)),
                                  _mm_cvtpd_ps(_mm_sub_sd(_mm_load_sd(m + 11), az0)));
        _MM_TRANSPOSE4_PS(c0, c1, c2, c3); // now the rows; c3, the last row, is zeros (not written)
        __m128i inf = _mm_or_si128(
            _mm_or_si128(_mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(c0), exponent), exponent),
                         _mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(c1), exponent), exponent)),
            _mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(c2), exponent), exponent));
        const bool ok = _mm_movemask_epi8(inf) == 0;
        if (!ok) c0 = c1 = c2 = _mm_setzero_ps();
        float* r = out + i * kTransformFloats;
        if (aligned) {
            _mm_stream_ps(r, c0);
            _mm_stream_ps(r + 4, c1);
            _mm_stream_ps(r + 8, c2);
        } else {
            _mm_storeu_ps(r, c0);
            _mm_storeu_ps(r + 4, c1);
            _mm_storeu_ps(r + 8, c2);
        }
        finite[i] = ok ? 1 : 0;
        bad += ok ? 0 : 1;
    }
    if (aligned) _mm_sfence(); // streaming stores are weakly ordered: visible before the caller issues the copy
    return bad;
}
#else
size_t packTransforms(const glm::dmat4x3* world, size_t count, const glm::dvec3& anchor, float* out, uint8_t* finite) {
    return packTransformsScalar(world, count, anchor, out, finite);
}
#endif

} // namespace breach
