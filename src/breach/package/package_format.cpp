// What the writer and the reader share: the checksum and section names (docs/package.md).
#include "breach/package/package.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define BREACH_CRC_CLMUL 1
#include <immintrin.h>
#endif


namespace breach::package {

namespace {
// Slicing-by-8 (Intel's, as zlib's "braided" CRC does it in spirit): eight table lookups per 8 bytes instead of a
// dependent lookup per byte, about 5x the speed of the byte loop (the loader checks every byte of a package, so this
// is most of the load time of a package of textures). tables[0] is the classic byte table; tables[k][b] is the CRC
// of byte b followed by k zero bytes.
struct CrcTables {
    uint32_t t[8][256];
    CrcTables() {
        for (uint32_t i = 0; i < 256; ++i) {
            uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[0][i] = c;
        }
        for (uint32_t i = 0; i < 256; ++i)
            for (int k = 1; k < 8; ++k) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFF];
    }
};
} // namespace

namespace {
const CrcTables& tables() {
    static const CrcTables t;
    return t;
}

// The CRC register (not inverted) after data, slicing-by-8.
uint32_t crcRegister(uint32_t reg, const uint8_t* data, size_t size) {
    const auto& t = tables().t;
    size_t i = 0;
    for (; i + 8 <= size; i += 8) {
        // Little-endian assembly of the next 8 bytes (the format is little-endian; see docs/package.md).
        const uint32_t lo = (uint32_t(data[i]) | uint32_t(data[i + 1]) << 8 | uint32_t(data[i + 2]) << 16 |
                             uint32_t(data[i + 3]) << 24) ^ reg;
        const uint32_t hi = uint32_t(data[i + 4]) | uint32_t(data[i + 5]) << 8 | uint32_t(data[i + 6]) << 16 |
                            uint32_t(data[i + 7]) << 24;
        reg = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^
              t[3][hi & 0xFF] ^ t[2][(hi >> 8) & 0xFF] ^ t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
    }
    for (; i < size; ++i) reg = t[0][(reg ^ data[i]) & 0xFF] ^ (reg >> 8);
    return reg;
}

#if BREACH_CRC_CLMUL
// Carry-less multiplication folding (Intel's white paper "Fast CRC Computation for Generic Polynomials Using
// PCLMULQDQ", 2009), about 8x the slicing loop: four 128-bit lanes are folded forward 512 bits at a time, then into
// one lane 128 bits at a time. The constants are x^(512+32), x^(512-32), x^(128+32), x^(128-32) mod P, bit-reflected
// (P = 0x104C11DB7). Instead of the paper's Barrett reduction, the last 16-byte lane is run through the table loop:
// it has the same CRC as everything folded into it, because a reflected CRC register r before bytes B equals a zero
// register before B with r xored into B's first four bytes. Checked against the bitwise definition at every length
// and alignment up to 300 bytes (Package.Crc32MatchesTheDefinition).
__attribute__((target("pclmul,sse2"))) inline __m128i load(const uint8_t* q) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
}
__attribute__((target("pclmul,sse2"))) inline __m128i fold(__m128i x, __m128i k) {
    return _mm_xor_si128(_mm_clmulepi64_si128(x, k, 0x00), _mm_clmulepi64_si128(x, k, 0x11));
}

__attribute__((target("pclmul,sse2"))) uint32_t crcRegisterClmul(uint32_t reg, const uint8_t* p, size_t n) {
    const __m128i fold4 = _mm_set_epi64x(0x1c6e41596ll, 0x154442bd4ll); // hi, lo
    const __m128i fold1 = _mm_set_epi64x(0x0ccaa009ell, 0x1751997d0ll);
    __m128i x0 = _mm_xor_si128(load(p), _mm_cvtsi32_si128(int(reg))), x1 = load(p + 16), x2 = load(p + 32),
            x3 = load(p + 48);
    p += 64;
    n -= 64;
    for (; n >= 64; p += 64, n -= 64) {
        x0 = _mm_xor_si128(fold(x0, fold4), load(p));
        x1 = _mm_xor_si128(fold(x1, fold4), load(p + 16));
        x2 = _mm_xor_si128(fold(x2, fold4), load(p + 32));
        x3 = _mm_xor_si128(fold(x3, fold4), load(p + 48));
    }
    __m128i x = _mm_xor_si128(fold(x0, fold1), x1);
    x = _mm_xor_si128(fold(x, fold1), x2);
    x = _mm_xor_si128(fold(x, fold1), x3);
    for (; n >= 16; p += 16, n -= 16) x = _mm_xor_si128(fold(x, fold1), load(p));
    alignas(16) uint8_t last[16];
    _mm_store_si128(reinterpret_cast<__m128i*>(last), x);
    return crcRegister(crcRegister(0, last, 16), p, n);
}

bool hasClmul() {
    static const bool has = __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse2");
    return has;
}
#endif
} // namespace

uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc) {
#if BREACH_CRC_CLMUL
    if (size >= 64 && hasClmul()) return ~crcRegisterClmul(~crc, data, size);
#endif
    return ~crcRegister(~crc, data, size);
}

std::string fourccName(uint32_t kind) {
    static const char kHex[] = "0123456789abcdef";
    std::string s;
    for (int i = 0; i < 4; ++i) {
        const uint8_t c = uint8_t(kind >> (8 * i));
        if (c >= 0x20 && c < 0x7f && c != '\\') {
            s += char(c);
        } else {
            s += "\\x";
            s += kHex[c >> 4];
            s += kHex[c & 15];
        }
    }
    return s;
}

} // namespace breach::package
