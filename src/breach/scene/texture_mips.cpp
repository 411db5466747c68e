// CPU mip chains: a separable Kaiser-windowed sinc halving per level, sRGB colour filtered in linear light, normal
// maps renormalised, alpha-tested coverage kept per level. No GL, no threads, no libm transcendentals.
//
// Determinism: the same bytes on every run and machine. The weights are computed with + - * / sqrt floor ceil only (a
// Taylor sine and a series Bessel I0 below, not libm, whose last bits differ between C libraries), the sRGB tables
// are literals, every loop sums in a fixed order, and src/breach/CMakeLists.txt compiles this file with
// -ffp-contract=off so no compiler fuses a * b + c into an FMA on targets that have one (aarch64, x86 with
// -march=native). Nothing here depends on -ffast-math.
#include "breach/scene/texture_mips.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace breach {

namespace {

// GL enums as scene.h stores them (this module includes no GL header).
constexpr uint32_t kGlNearest = 9728, kGlLinear = 9729;
constexpr uint32_t kGlClampToEdge = 33071, kGlMirroredRepeat = 33648;

// sRGB byte -> linear (IEC 61966-2-1), each entry the float nearest the exact value (how both tables were made:
// below, at kSrgbThreshold).
constexpr float kSrgbToLinear[256] = {
    0.0f, 0x1.3e4568p-12f, 0x1.3e4568p-11f, 0x1.dd681cp-11f, 0x1.3e4568p-10f, 0x1.8dd6c2p-10f, 0x1.dd681cp-10f,
    0x1.167cbap-9f, 0x1.3e4568p-9f, 0x1.660e14p-9f, 0x1.8dd6c2p-9f, 0x1.b6a31cp-9f, 0x1.e1e31ep-9f, 0x1.07c38cp-8f,
    0x1.1fcc2cp-8f, 0x1.390ffap-8f, 0x1.53936cp-8f, 0x1.6f5adep-8f, 0x1.8c6a94p-8f, 0x1.aac6cp-8f, 0x1.ca7382p-8f,
    0x1.eb74e2p-8f, 0x1.06e76cp-7f, 0x1.18c2a6p-7f, 0x1.2b4e0ap-7f, 0x1.3e8b7cp-7f, 0x1.527cd6p-7f, 0x1.6723eep-7f,
    0x1.7c8292p-7f, 0x1.929a88p-7f, 0x1.a96d92p-7f, 0x1.c0fd68p-7f, 0x1.d94bbep-7f, 0x1.f25a44p-7f, 0x1.061552p-6f,
    0x1.135f3ep-6f, 0x1.210bb8p-6f, 0x1.2f1b8cp-6f, 0x1.3d8f84p-6f, 0x1.4c6866p-6f, 0x1.5ba6fap-6f, 0x1.6b4c04p-6f,
    0x1.7b5842p-6f, 0x1.8bcc74p-6f, 0x1.9ca958p-6f, 0x1.adefaap-6f, 0x1.bfa02p-6f, 0x1.d1bb74p-6f, 0x1.e4425ap-6f,
    0x1.f73586p-6f, 0x1.054ad4p-5f, 0x1.0f31bap-5f, 0x1.194fccp-5f, 0x1.23a55ep-5f, 0x1.2e32c8p-5f, 0x1.38f86p-5f,
    0x1.43f678p-5f, 0x1.4f2d64p-5f, 0x1.5a9d76p-5f, 0x1.664702p-5f, 0x1.722a56p-5f, 0x1.7e47c8p-5f, 0x1.8a9fa4p-5f,
    0x1.97323ap-5f, 0x1.a3ffd8p-5f, 0x1.b108dp-5f, 0x1.be4d6cp-5f, 0x1.cbcdfap-5f, 0x1.d98ac6p-5f, 0x1.e7841cp-5f,
    0x1.f5ba48p-5f, 0x1.0216cap-4f, 0x1.096f26p-4f, 0x1.10e65cp-4f, 0x1.187c9p-4f, 0x1.2031e8p-4f, 0x1.280688p-4f,
    0x1.2ffa92p-4f, 0x1.380e2ap-4f, 0x1.404174p-4f, 0x1.489494p-4f, 0x1.5107acp-4f, 0x1.599adep-4f, 0x1.624e4ep-4f,
    0x1.6b221ep-4f, 0x1.74167p-4f, 0x1.7d2b66p-4f, 0x1.86612p-4f, 0x1.8fb7cp-4f, 0x1.992f68p-4f, 0x1.a2c83ap-4f,
    0x1.ac8256p-4f, 0x1.b65ddcp-4f, 0x1.c05aecp-4f, 0x1.ca79a8p-4f, 0x1.d4ba3p-4f, 0x1.df1ca2p-4f, 0x1.e9a12p-4f,
    0x1.f447cap-4f, 0x1.ff10bcp-4f, 0x1.04fe0cp-3f, 0x1.0a84fep-3f, 0x1.101d44p-3f, 0x1.15c6eep-3f, 0x1.1b8208p-3f,
    0x1.214ea6p-3f, 0x1.272cd4p-3f, 0x1.2d1ca2p-3f, 0x1.331e1ep-3f, 0x1.393158p-3f, 0x1.3f566p-3f, 0x1.458d42p-3f,
    0x1.4bd60ep-3f, 0x1.5230d4p-3f, 0x1.589dap-3f, 0x1.5f1c84p-3f, 0x1.65ad8ap-3f, 0x1.6c50c4p-3f, 0x1.73063ep-3f,
    0x1.79ce06p-3f, 0x1.80a82ep-3f, 0x1.8794cp-3f, 0x1.8e93ccp-3f, 0x1.95a55ep-3f, 0x1.9cc986p-3f, 0x1.a40052p-3f,
    0x1.ab49cep-3f, 0x1.b2a60ap-3f, 0x1.ba1512p-3f, 0x1.c196f4p-3f, 0x1.c92bbep-3f, 0x1.d0d37cp-3f, 0x1.d88e3ep-3f,
    0x1.e05c0ep-3f, 0x1.e83cfcp-3f, 0x1.f03116p-3f, 0x1.f83866p-3f, 0x1.00297ep-2f, 0x1.044072p-2f, 0x1.086116p-2f,
    0x1.0c8b7p-2f, 0x1.10bf86p-2f, 0x1.14fd6p-2f, 0x1.194502p-2f, 0x1.1d9676p-2f, 0x1.21f1bep-2f, 0x1.2656e4p-2f,
    0x1.2ac5ecp-2f, 0x1.2f3edep-2f, 0x1.33c1cp-2f, 0x1.384e98p-2f, 0x1.3ce56cp-2f, 0x1.418642p-2f, 0x1.46312p-2f,
    0x1.4ae60ep-2f, 0x1.4fa51p-2f, 0x1.546e2cp-2f, 0x1.59416cp-2f, 0x1.5e1edp-2f, 0x1.630664p-2f, 0x1.67f82ap-2f,
    0x1.6cf428p-2f, 0x1.71fa68p-2f, 0x1.770aecp-2f, 0x1.7c25bcp-2f, 0x1.814adcp-2f, 0x1.867a54p-2f, 0x1.8bb428p-2f,
    0x1.90f86p-2f, 0x1.9647p-2f, 0x1.9ba01p-2f, 0x1.a10394p-2f, 0x1.a67192p-2f, 0x1.abea1p-2f, 0x1.b16d14p-2f,
    0x1.b6faa4p-2f, 0x1.bc92c6p-2f, 0x1.c2357ep-2f, 0x1.c7e2d2p-2f, 0x1.cd9acap-2f, 0x1.d35d6ap-2f, 0x1.d92ab6p-2f,
    0x1.df02b8p-2f, 0x1.e4e57p-2f, 0x1.ead2e8p-2f, 0x1.f0cb26p-2f, 0x1.f6ce2cp-2f, 0x1.fcdcp-2f, 0x1.017a56p-1f,
    0x1.048c18p-1f, 0x1.07a34ap-1f, 0x1.0abfeep-1f, 0x1.0de208p-1f, 0x1.11099ap-1f, 0x1.1436a8p-1f, 0x1.176932p-1f,
    0x1.1aa13ep-1f, 0x1.1ddecap-1f, 0x1.2121dep-1f, 0x1.246a7ap-1f, 0x1.27b8ap-1f, 0x1.2b0c54p-1f, 0x1.2e6598p-1f,
    0x1.31c46ep-1f, 0x1.3528dcp-1f, 0x1.3892ep-1f, 0x1.3c028p-1f, 0x1.3f77bcp-1f, 0x1.42f29ap-1f, 0x1.467318p-1f,
    0x1.49f93ep-1f, 0x1.4d850ap-1f, 0x1.511682p-1f, 0x1.54ada4p-1f, 0x1.584a78p-1f, 0x1.5becfep-1f, 0x1.5f9538p-1f,
    0x1.634328p-1f, 0x1.66f6d4p-1f, 0x1.6ab03ap-1f, 0x1.6e6f6p-1f, 0x1.723448p-1f, 0x1.75fef4p-1f, 0x1.79cf64p-1f,
    0x1.7da59ep-1f, 0x1.8181a4p-1f, 0x1.856378p-1f, 0x1.894b1cp-1f, 0x1.8d3892p-1f, 0x1.912bdep-1f, 0x1.9525p-1f,
    0x1.9923fep-1f, 0x1.9d28d8p-1f, 0x1.a13392p-1f, 0x1.a5442cp-1f, 0x1.a95aacp-1f, 0x1.ad771p-1f, 0x1.b1995ep-1f,
    0x1.b5c198p-1f, 0x1.b9efbep-1f, 0x1.be23d4p-1f, 0x1.c25ddep-1f, 0x1.c69ddcp-1f, 0x1.cae3d2p-1f, 0x1.cf2fcp-1f,
    0x1.d381aap-1f, 0x1.d7d994p-1f, 0x1.dc377ep-1f, 0x1.e09b6ap-1f, 0x1.e5055cp-1f, 0x1.e97556p-1f, 0x1.edeb5cp-1f,
    0x1.f2676cp-1f, 0x1.f6e98cp-1f, 0x1.fb71bcp-1f, 0x1p+0f,
};

// kSrgbThreshold[b]: the smallest float >= decode((b + 0.5) / 255), so a linear value v encodes to the byte
// round(encode(v) * 255) = the number of thresholds <= v, exactly. Both tables: Python's decimal module at 60 digits,
// decode(c) = c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4, then rounded to float32 (nearest here,
// upwards for the thresholds); tests/unit/test_texture_mips.cpp checks them against double-precision pow.
constexpr float kSrgbThreshold[255] = {
    0x1.3e4568p-13f, 0x1.dd681cp-12f, 0x1.8dd6c2p-11f, 0x1.167cbcp-10f, 0x1.660e16p-10f, 0x1.b59f7p-10f, 0x1.029866p-9f,
    0x1.2a6112p-9f, 0x1.5229bep-9f, 0x1.79f26cp-9f, 0x1.a1e5a2p-9f, 0x1.cbf736p-9f, 0x1.f86806p-9f, 0x1.13a0cp-8f,
    0x1.2c4666p-8f, 0x1.46297ap-8f, 0x1.614e62p-8f, 0x1.7db96ep-8f, 0x1.9b6edap-8f, 0x1.ba72cep-8f, 0x1.dac95ep-8f,
    0x1.fc768cp-8f, 0x1.0fbf22p-7f, 0x1.21f236p-7f, 0x1.34d664p-7f, 0x1.486d9p-7f, 0x1.5cb98ep-7f, 0x1.71bc34p-7f,
    0x1.877748p-7f, 0x1.9dec9p-7f, 0x1.b51dc8p-7f, 0x1.cd0ca8p-7f, 0x1.e5bae2p-7f, 0x1.ff2a1ep-7f, 0x1.0cae04p-6f,
    0x1.1a291ep-6f, 0x1.28072cp-6f, 0x1.3648f8p-6f, 0x1.44ef4cp-6f, 0x1.53fafp-6f, 0x1.636ca6p-6f, 0x1.73453p-6f,
    0x1.838552p-6f, 0x1.942dc6p-6f, 0x1.a53f48p-6f, 0x1.b6ba96p-6f, 0x1.c8a064p-6f, 0x1.daf16ap-6f, 0x1.edae5cp-6f,
    0x1.006bf8p-5f, 0x1.0a3768p-5f, 0x1.1439d8p-5f, 0x1.1e73ap-5f, 0x1.28e514p-5f, 0x1.338e8ap-5f, 0x1.3e7058p-5f,
    0x1.498acep-5f, 0x1.54de44p-5f, 0x1.606b08p-5f, 0x1.6c316ep-5f, 0x1.7831c8p-5f, 0x1.846c64p-5f, 0x1.90e194p-5f,
    0x1.9d91a4p-5f, 0x1.aa7ce6p-5f, 0x1.b7a3a6p-5f, 0x1.c5063p-5f, 0x1.d2a4d4p-5f, 0x1.e07fdcp-5f, 0x1.ee9794p-5f,
    0x1.fcec48p-5f, 0x1.05bf2p-4f, 0x1.0d26e4p-4f, 0x1.14ad96p-4f, 0x1.1c5356p-4f, 0x1.24184ep-4f, 0x1.2bfc9ep-4f,
    0x1.34006ap-4f, 0x1.3c23d8p-4f, 0x1.446708p-4f, 0x1.4cca2p-4f, 0x1.554d4p-4f, 0x1.5df08ep-4f, 0x1.66b42ap-4f,
    0x1.6f9836p-4f, 0x1.789cd6p-4f, 0x1.81c228p-4f, 0x1.8b0852p-4f, 0x1.946f72p-4f, 0x1.9df7acp-4f, 0x1.a7a11ep-4f,
    0x1.b16beap-4f, 0x1.bb5832p-4f, 0x1.c56614p-4f, 0x1.cf95b2p-4f, 0x1.d9e72ap-4f, 0x1.e45aap-4f, 0x1.eef02ep-4f,
    0x1.f9a7f8p-4f, 0x1.02410ep-3f, 0x1.07bf5cp-3f, 0x1.0d4ef6p-3f, 0x1.12efecp-3f, 0x1.18a24cp-3f, 0x1.1e6628p-3f,
    0x1.243b8ap-3f, 0x1.2a2286p-3f, 0x1.301b2ap-3f, 0x1.362584p-3f, 0x1.3c41a2p-3f, 0x1.426f96p-3f, 0x1.48af6cp-3f,
    0x1.4f0132p-3f, 0x1.5564fap-3f, 0x1.5bdadp-3f, 0x1.6262c2p-3f, 0x1.68fcep-3f, 0x1.6fa938p-3f, 0x1.7667d8p-3f,
    0x1.7d38cep-3f, 0x1.841c2ap-3f, 0x1.8b11f6p-3f, 0x1.921a44p-3f, 0x1.99352p-3f, 0x1.a06298p-3f, 0x1.a7a2bap-3f,
    0x1.aef594p-3f, 0x1.b65b34p-3f, 0x1.bdd3a8p-3f, 0x1.c55efcp-3f, 0x1.ccfd3ep-3f, 0x1.d4ae7cp-3f, 0x1.dc72c4p-3f,
    0x1.e44a22p-3f, 0x1.ec34a4p-3f, 0x1.f43258p-3f, 0x1.fc434ap-3f, 0x1.0233c4p-2f, 0x1.064f8ep-2f, 0x1.0a750cp-2f,
    0x1.0ea444p-2f, 0x1.12dd3ap-2f, 0x1.171ff8p-2f, 0x1.1b6c82p-2f, 0x1.1fc2ep-2f, 0x1.242316p-2f, 0x1.288d2cp-2f,
    0x1.2d012ap-2f, 0x1.317f12p-2f, 0x1.3606eep-2f, 0x1.3a98c4p-2f, 0x1.3f3498p-2f, 0x1.43da7p-2f, 0x1.488a56p-2f,
    0x1.4d444cp-2f, 0x1.52085cp-2f, 0x1.56d688p-2f, 0x1.5baedap-2f, 0x1.609154p-2f, 0x1.657ep-2f, 0x1.6a74e2p-2f,
    0x1.6f76p-2f, 0x1.748162p-2f, 0x1.79970ap-2f, 0x1.7eb702p-2f, 0x1.83e14ep-2f, 0x1.8915f2p-2f, 0x1.8e54f8p-2f,
    0x1.939e64p-2f, 0x1.98f23cp-2f, 0x1.9e5084p-2f, 0x1.a3b944p-2f, 0x1.a92c82p-2f, 0x1.aeaa42p-2f, 0x1.b4328cp-2f,
    0x1.b9c564p-2f, 0x1.bf62dp-2f, 0x1.c50ad4p-2f, 0x1.cabd7ap-2f, 0x1.d07ac6p-2f, 0x1.d642bap-2f, 0x1.dc1562p-2f,
    0x1.e1f2bep-2f, 0x1.e7dad6p-2f, 0x1.edcdbp-2f, 0x1.f3cb5p-2f, 0x1.f9d3bcp-2f, 0x1.ffe6fcp-2f, 0x1.03028ap-1f,
    0x1.061704p-1f, 0x1.0930eep-1f, 0x1.0c504ep-1f, 0x1.0f7524p-1f, 0x1.129f72p-1f, 0x1.15cf3ep-1f, 0x1.190488p-1f,
    0x1.1c3f54p-1f, 0x1.1f7fa4p-1f, 0x1.22c57cp-1f, 0x1.2610dcp-1f, 0x1.2961c8p-1f, 0x1.2cb844p-1f, 0x1.301452p-1f,
    0x1.3375f4p-1f, 0x1.36dd2cp-1f, 0x1.3a49fep-1f, 0x1.3dbc6cp-1f, 0x1.413478p-1f, 0x1.44b226p-1f, 0x1.483578p-1f,
    0x1.4bbe7p-1f, 0x1.4f4d12p-1f, 0x1.52e15ep-1f, 0x1.567b5ap-1f, 0x1.5a1b06p-1f, 0x1.5dc064p-1f, 0x1.616b7ap-1f,
    0x1.651c48p-1f, 0x1.68d2dp-1f, 0x1.6c8f16p-1f, 0x1.70511ep-1f, 0x1.7418e6p-1f, 0x1.77e674p-1f, 0x1.7bb9cap-1f,
    0x1.7f92eap-1f, 0x1.8371d6p-1f, 0x1.87569p-1f, 0x1.8b411ep-1f, 0x1.8f317ep-1f, 0x1.9327b6p-1f, 0x1.9723c6p-1f,
    0x1.9b25bp-1f, 0x1.9f2d7ap-1f, 0x1.a33b24p-1f, 0x1.a74ebp-1f, 0x1.ab6822p-1f, 0x1.af877cp-1f, 0x1.b3acbep-1f,
    0x1.b7d7eep-1f, 0x1.bc090cp-1f, 0x1.c0401cp-1f, 0x1.c47d2p-1f, 0x1.c8c018p-1f, 0x1.cd090ap-1f, 0x1.d157f6p-1f,
    0x1.d5acep-1f, 0x1.da07cap-1f, 0x1.de68b4p-1f, 0x1.e2cfa4p-1f, 0x1.e73c9ap-1f, 0x1.ebaf98p-1f, 0x1.f028a2p-1f,
    0x1.f4a7bap-1f, 0x1.f92ce2p-1f, 0x1.fdb81cp-1f,
};

// Linear -> sRGB byte, exact (the byte nearest encode(v) * 255): a 4096-bucket table, made at compile time, gives
// the smallest byte of v's bucket, then a step or two over the thresholds (near black, where the curve is
// steepest, a bucket holds one byte boundary at most).
struct SrgbEncoder {
    uint8_t first[4096]{};
    constexpr SrgbEncoder() {
        uint32_t b = 0;
        for (uint32_t i = 0; i < 4096; ++i) {
            const float v = float(i) / 4096.0f; // exact
            while (b < 255 && v >= kSrgbThreshold[b]) ++b;
            first[i] = uint8_t(b);
        }
    }
};
constexpr SrgbEncoder kEncoder{};

inline uint8_t encodeSrgb(float v) {
    if (!(v > 0.0f)) return 0; // NaN too
    if (v >= 1.0f) return 255;
    uint32_t b = kEncoder.first[uint32_t(v * 4096.0f)]; // v * 2^12 is exact, < 4096
    while (b < 255 && v >= kSrgbThreshold[b]) ++b;
    return uint8_t(b);
}

inline uint8_t encodeUnorm(float v) {
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 255;
    return uint8_t(v * 255.0f + 0.5f);
}

// The filter: a windowed sinc, sinc(x) * I0(alpha * sqrt(1 - (x/R)^2)) / I0(alpha), x in destination texels,
// R = 2 (8 taps per output for even sizes), alpha = 3. Why this one, measured on the even-size taps (frequency
// response H at f cycles per source texel; the new Nyquist is f = 0.25):
//   box 2x2:            H(0.125) 0.92, H(0.25) 0.71, stop band (f >= 0.3) RMS 0.35 - blurs and aliases most
//   tent (4 taps):      H(0.125) 0.79, RMS 0.08 - little aliasing but a third of the pass band gone: blurry
//   Lanczos-2 (8 taps): H(0.125) 0.94, RMS 0.10
//   this (8 taps):      H(0.125) 1.01, H(0.25) 0.50, RMS 0.08 - flat pass band, Lanczos-2's cost, less aliasing
//   Kaiser R=3, alpha 4 (NVTT's Kaiser, 12 taps): RMS 0.05, 1.5x the work for a step 8 bits barely show.
// alpha 2 sharpens (H(0.125) 1.09, compounding over levels); alpha 4 softens (0.96). The negative lobes (-0.055,
// -0.021) ring by up to 8% at hard edges; colour and alpha are clamped when stored. Odd sizes (GL's floor(n/2):
// 5 -> 2) get the same kernel stretched to their true ratio n / m, with per-output phases (polyphase), so no
// source texel is dropped or counted twice. Each level is made from the one above it in float, not from bytes.
constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kRadius = 2.0;
constexpr double kAlpha = 3.0;

// sin(pi x) for |x| <= 8: range-reduced Taylor series (|pi r| <= pi/2, 13 terms: below 1e-16).
double sinPi(double x) {
    const double n = std::floor(x + 0.5);
    const double r = (x - n) * kPi;
    const double r2 = r * r;
    double term = r, sum = r;
    for (int k = 1; k < 14; ++k) {
        term = -term * r2 / double((2 * k) * (2 * k + 1));
        sum += term;
    }
    return (int64_t(n) & 1) != 0 ? -sum : sum;
}

// Modified Bessel function of the first kind, order 0, by its power series (x <= 3 here: 30 terms is exact).
double besselI0(double x) {
    const double q = x * x / 4.0;
    double term = 1.0, sum = 1.0;
    for (int k = 1; k < 30; ++k) {
        term = term * q / double(k * k);
        sum += term;
    }
    return sum;
}

double kernel(double x) {
    static const double i0Alpha = besselI0(kAlpha);
    if (x <= -kRadius || x >= kRadius) return 0.0;
    const double sinc = x == 0.0 ? 1.0 : sinPi(x) / (kPi * x);
    const double t = x / kRadius;
    return sinc * besselI0(kAlpha * std::sqrt(1.0 - t * t)) / i0Alpha;
}

// Source texel j of an axis of n texels, seen through the sampler's wrap mode (GL's rules for texel indices).
uint32_t wrapIndex(int64_t j, uint32_t n, uint32_t wrap) {
    const int64_t size = int64_t(n);
    if (wrap == kGlClampToEdge) return uint32_t(std::clamp<int64_t>(j, 0, size - 1));
    if (wrap == kGlMirroredRepeat) {
        const int64_t m = ((j % (2 * size)) + 2 * size) % (2 * size);
        return uint32_t(m < size ? m : 2 * size - 1 - m);
    }
    return uint32_t(((j % size) + size) % size); // REPEAT, and anything else (applySamplerState: unknown -> REPEAT)
}

// One axis of one level: for output i, taps [i * stride, i * stride + count[i]) of index and weight. A level halves
// (m = floor(n / 2), so n / m <= 3): at most 2 * 2 * 3 + 1 = 13 taps.
constexpr uint32_t kMaxTaps = 14;
struct AxisFilter {
    uint32_t stride = 0;
    std::vector<uint32_t> count, index; // index: already wrapped source texel
    std::vector<float> weight;          // sums to 1 (in double, before rounding) per output
};

AxisFilter makeAxisFilter(uint32_t n, uint32_t m, uint32_t wrap) {
    AxisFilter f;
    if (n == m) { // an axis of 1 texel stays 1: a copy (x * 1 + 0 is x exactly)
        f.stride = 1;
        f.count.assign(m, 1);
        for (uint32_t i = 0; i < m; ++i) f.index.push_back(i);
        f.weight.assign(m, 1.0f);
        return f;
    }
    const double scale = double(n) / double(m);
    const double reach = kRadius * scale; // in source texels
    f.stride = std::min(uint32_t(2.0 * reach) + 2, kMaxTaps);
    f.count.assign(m, 0);
    f.index.assign(size_t(m) * f.stride, 0);
    f.weight.assign(size_t(m) * f.stride, 0.0f);
    double w[kMaxTaps];
    int64_t offset[kMaxTaps];
    uint32_t c = 0;
    for (uint32_t i = 0; i < m; ++i) {
        const double centre = (double(i) + 0.5) * scale - 0.5; // texel centres at integers
        const int64_t first = int64_t(std::ceil(centre - reach)), last = int64_t(std::floor(centre + reach));
        // An even n has one phase (centre - first is the same for every output): its weights are output 0's.
        if (i == 0 || n != 2 * m) {
            double sum = 0.0;
            c = 0;
            for (int64_t j = first; j <= last && c < f.stride; ++j) {
                const double k = kernel((double(j) - centre) / scale);
                if (k == 0.0) continue;
                w[c] = k;
                offset[c] = j - first;
                sum += k;
                ++c;
            }
            for (uint32_t t = 0; t < c; ++t) w[t] /= sum;
        }
        for (uint32_t t = 0; t < c; ++t) {
            f.index[size_t(i) * f.stride + t] = wrapIndex(first + offset[t], n, wrap);
            f.weight[size_t(i) * f.stride + t] = float(w[t]);
        }
        f.count[i] = c;
    }
    return f;
}

// Sums taps rows of rowFloats floats into out, each element 0 + r0 * w0 + r1 * w1 + ... in tap order. The 8 taps of
// every even size get a loop with the taps unrolled inside (it vectorises along the row on GCC and Clang; GCC's
// unroll-and-jam turns the generic loop's block version scalar); other counts (odd sizes) add one tap at a time
// into the row, which sums in the same order.
template <uint32_t Taps>
void sumRowsFixed(const float* const* src, const float* weight, size_t rowFloats, float* out) {
    const float* s[Taps];
    float w[Taps];
    for (uint32_t t = 0; t < Taps; ++t) {
        s[t] = src[t];
        w[t] = weight[t];
    }
    for (size_t k = 0; k < rowFloats; ++k) {
        float a = 0.0f;
        for (uint32_t t = 0; t < Taps; ++t) a += s[t][k] * w[t];
        out[k] = a;
    }
}

void sumRows(const float* const* src, const float* weight, uint32_t taps, size_t rowFloats, float* out) {
    if (taps == 8) return sumRowsFixed<8>(src, weight, rowFloats, out);
    std::fill(out, out + rowFloats, 0.0f);
    for (uint32_t t = 0; t < taps; ++t) {
        const float* s = src[t];
        const float w = weight[t];
        for (size_t k = 0; k < rowFloats; ++k) out[k] += s[k] * w;
    }
}

// One RGBA row filtered along its length into f.count.size() texels.
void filterRow(const float* row, const AxisFilter& f, float* out) {
    for (size_t x = 0; x < f.count.size(); ++x) {
        float a0 = 0.0f, a1 = 0.0f, a2 = 0.0f, a3 = 0.0f;
        const uint32_t* idx = f.index.data() + x * f.stride;
        const float* wt = f.weight.data() + x * f.stride;
        for (uint32_t t = 0; t < f.count[x]; ++t) {
            const float* p = row + size_t(idx[t]) * 4;
            a0 += p[0] * wt[t];
            a1 += p[1] * wt[t];
            a2 += p[2] * wt[t];
            a3 += p[3] * wt[t];
        }
        out[x * 4 + 0] = a0;
        out[x * 4 + 1] = a1;
        out[x * 4 + 2] = a2;
        out[x * 4 + 3] = a3;
    }
}

// The rows of a level 1 and above: its float buffer.
struct FloatRows {
    const float* data;
    size_t rowFloats;
    void fetch(const uint32_t* rows, uint32_t n, const float** out) const {
        for (uint32_t i = 0; i < n; ++i) out[i] = data + size_t(rows[i]) * rowFloats;
    }
};

// The rows of level 0, decoded from bytes as the filter asks for them into a few cached rows: the largest level is
// never copied to floats whole (that copy is four times the texture's bytes in fresh pages: its page faults alone
// took a third of the time on a 2048^2 texture). Each row is decoded once, the wrapped-around border rows twice.
class ByteRows {
public:
    ByteRows(const Texture& t, TextureUsage usage)
        : bytes_(t.rgba8.data()), width_(t.width), rowFloats_(size_t(t.width) * 4), cache_(kSlots * rowFloats_) {
        for (int b = 0; b < 256; ++b) {
            unorm_[b] = float(b) / 255.0f;
            snorm_[b] = float(2 * b - 255) / 255.0f; // the shader's b / 255 * 2 - 1
        }
        rgb_ = usage == TextureUsage::Color ? kSrgbToLinear : usage == TextureUsage::Normal ? snorm_ : unorm_;
        std::fill(row_, row_ + kSlots, UINT32_MAX);
    }

    // out[i] = row rows[i], valid until the next fetch (at most kMaxTaps rows a call, so they all fit at once).
    void fetch(const uint32_t* rows, uint32_t n, const float** out) {
        ++epoch_;
        int slot[kMaxTaps];
        for (uint32_t i = 0; i < n; ++i) slot[i] = find(rows[i]);
        for (uint32_t i = 0; i < n; ++i) {
            if (slot[i] < 0) slot[i] = find(rows[i]); // decoded for an earlier tap of this call
            if (slot[i] < 0) slot[i] = decode(rows[i]);
            out[i] = cache_.data() + size_t(slot[i]) * rowFloats_;
        }
    }

private:
    static constexpr int kSlots = int(kMaxTaps) + 2;

    int find(uint32_t row) {
        for (int s = 0; s < kSlots; ++s)
            if (row_[s] == row) {
                pinned_[s] = epoch_;
                used_[s] = ++clock_;
                return s;
            }
        return -1;
    }

    int decode(uint32_t row) {
        int victim = -1;
        for (int s = 0; s < kSlots; ++s) // least recently used of the slots this call has not handed out
            if (pinned_[s] != epoch_ && (victim < 0 || used_[s] < used_[victim])) victim = s;
        const uint8_t* p = bytes_ + size_t(row) * width_ * 4;
        float* o = cache_.data() + size_t(victim) * rowFloats_;
        for (size_t i = 0; i < rowFloats_; i += 4) {
            o[i + 0] = rgb_[p[i + 0]];
            o[i + 1] = rgb_[p[i + 1]];
            o[i + 2] = rgb_[p[i + 2]];
            o[i + 3] = unorm_[p[i + 3]]; // alpha is linear in every usage
        }
        row_[victim] = row;
        pinned_[victim] = epoch_;
        used_[victim] = ++clock_;
        return victim;
    }

    const uint8_t* bytes_;
    size_t width_, rowFloats_;
    std::vector<float> cache_;
    float unorm_[256], snorm_[256];
    const float* rgb_;
    uint32_t row_[kSlots];
    uint64_t pinned_[kSlots] = {}, used_[kSlots] = {};
    uint64_t epoch_ = 0, clock_ = 0;
};

// w x h -> nw x nh: per output row, the vertical taps summed into one full-width row, then that row filtered
// along its length. Only the output level is a whole buffer.
template <typename Rows>
void halve(Rows& rows, uint32_t w, uint32_t h, uint32_t nw, uint32_t nh, const Texture& t, std::vector<float>& row,
           std::vector<float>& out) {
    const AxisFilter fy = makeAxisFilter(h, nh, t.wrapT), fx = makeAxisFilter(w, nw, t.wrapS);
    row.resize(size_t(w) * 4);
    out.resize(size_t(nw) * nh * 4);
    const float* src[kMaxTaps];
    for (uint32_t y = 0; y < nh; ++y) {
        rows.fetch(fy.index.data() + size_t(y) * fy.stride, fy.count[y], src);
        sumRows(src, fy.weight.data() + size_t(y) * fy.stride, fy.count[y], size_t(w) * 4, row.data());
        filterRow(row.data(), fx, out.data() + size_t(y) * nw * 4);
    }
}

// Unit vectors again after filtering (a filtered normal is shorter where the normals it averages disagree).
void renormalise(std::vector<float>& level) {
    for (size_t i = 0; i < level.size(); i += 4) {
        const float x = level[i], y = level[i + 1], z = level[i + 2];
        const float len2 = x * x + y * y + z * z;
        if (len2 > 1e-12f) {
            const float inv = 1.0f / std::sqrt(len2);
            level[i] = x * inv;
            level[i + 1] = y * inv;
            level[i + 2] = z * inv;
        } else { // opposite normals cancelled: flat
            level[i] = 0.0f;
            level[i + 1] = 0.0f;
            level[i + 2] = 1.0f;
        }
    }
}

// The smallest float whose stored alpha byte (encodeUnorm) reaches cutoffByte (1..255): encodeUnorm is monotonic,
// and so are positive floats' bit patterns, so a bisection over the bits finds it exactly.
float smallestPassing(uint32_t cutoffByte) {
    uint32_t lo = 0, hi = 0x3F800000u; // 0.0f, 1.0f (encodes to 255, which passes)
    while (lo < hi) {
        const uint32_t mid = lo + (hi - lo) / 2;
        float v;
        std::memcpy(&v, &mid, sizeof v);
        if (encodeUnorm(v) >= cutoffByte) hi = mid;
        else lo = mid + 1;
    }
    float v;
    std::memcpy(&v, &lo, sizeof v);
    return v;
}

// Alphas that pass after scaling by s: encodeUnorm(a * s) >= cutoffByte, i.e. a * s >= the smallest passing value
// (a compare that vectorises; NaN fails both).
size_t passing(const std::vector<float>& alpha, float s, float smallest) {
    uint32_t n = 0; // texel counts are below 2^32 (16384^2 at most)
    for (float a : alpha) n += a * s >= smallest;
    return n;
}

// The alpha scale that makes the level's passing fraction closest to level 0's (Castano, "Computing alpha
// mipmaps", 2010: coverage is monotonic in the scale, so bisection finds it).
float coverageScale(const std::vector<float>& level, uint32_t cutoffByte, double coverage) {
    std::vector<float> alpha(level.size() / 4);
    for (size_t i = 0; i < alpha.size(); ++i) alpha[i] = level[i * 4 + 3];
    const float smallest = smallestPassing(cutoffByte);
    const double target = coverage * double(alpha.size());
    float lo = 0.0f, hi = 1.0f;
    while (double(passing(alpha, hi, smallest)) < target && hi < 65536.0f) hi *= 2.0f;
    for (int i = 0; i < 24; ++i) {
        const float mid = (lo + hi) * 0.5f;
        if (double(passing(alpha, mid, smallest)) < target) lo = mid;
        else hi = mid;
    }
    const double below = target - double(passing(alpha, lo, smallest));
    const double above = double(passing(alpha, hi, smallest)) - target;
    return below < above ? lo : hi;
}

template <typename EncodeRgb>
void encodeLevel(const std::vector<float>& level, float alphaScale, uint8_t* out, EncodeRgb rgb) {
    for (size_t i = 0; i < level.size(); i += 4) {
        out[i + 0] = rgb(level[i + 0]);
        out[i + 1] = rgb(level[i + 1]);
        out[i + 2] = rgb(level[i + 2]);
        out[i + 3] = encodeUnorm(level[i + 3] * alphaScale);
    }
}

void encodeLevel(const std::vector<float>& level, TextureUsage usage, float alphaScale, uint8_t* out) {
    switch (usage) {
    case TextureUsage::Color: return encodeLevel(level, alphaScale, out, encodeSrgb);
    case TextureUsage::Normal:
        return encodeLevel(level, alphaScale, out, [](float v) { return encodeUnorm(v * 0.5f + 0.5f); });
    case TextureUsage::Linear: return encodeLevel(level, alphaScale, out, encodeUnorm);
    }
}

} // namespace

uint32_t mipLevelCount(uint32_t width, uint32_t height) {
    uint32_t levels = 1;
    for (uint32_t s = std::max(width, height); s > 1; s >>= 1) ++levels;
    return levels;
}

uint64_t mipLevelOffset(uint32_t width, uint32_t height, uint32_t level) {
    uint64_t offset = 0;
    for (uint32_t l = 1; l < level; ++l) offset += uint64_t(mipLevelSize(width, l)) * mipLevelSize(height, l) * 4;
    return offset;
}

bool usesMipmaps(const Texture& t) {
    return t.minFilter != kGlNearest && t.minFilter != kGlLinear && mipLevelCount(t.width, t.height) > 1;
}

std::vector<uint8_t> buildMipChain(const Texture& t, const MipChainPlan& plan) {
    const uint32_t levels = mipLevelCount(t.width, t.height);
    if (levels <= 1 || t.rgba8.size() != size_t(t.width) * t.height * 4) return {};
    std::vector<uint8_t> chain(mipChainBytes(t.width, t.height));

    // Alpha test: the byte the stored alpha must reach, and level 0's passing fraction.
    uint32_t cutoffByte = 0;
    double coverage = 0.0;
    if (plan.alphaCutoff > 0.0f && plan.alphaCutoff <= 1.0f) {
        while (cutoffByte < 255 && float(cutoffByte) / 255.0f < plan.alphaCutoff) ++cutoffByte;
        size_t pass = 0;
        for (size_t i = 3; i < t.rgba8.size(); i += 4) pass += t.rgba8[i] >= cutoffByte;
        coverage = double(pass) / double(size_t(t.width) * t.height);
        if (pass == 0) cutoffByte = 0; // nothing passes at level 0: no coverage to keep, filter alpha plainly
    }

    // Level 1 from level 0's bytes, then each level from the float values of the one above.
    std::vector<float> cur, next, row;
    uint32_t w = t.width, h = t.height;
    for (uint32_t level = 1; level < levels; ++level) {
        const uint32_t nw = mipLevelSize(t.width, level), nh = mipLevelSize(t.height, level);
        if (level == 1) {
            ByteRows rows(t, plan.usage);
            halve(rows, w, h, nw, nh, t, row, next);
        } else {
            FloatRows rows{cur.data(), size_t(w) * 4};
            halve(rows, w, h, nw, nh, t, row, next);
        }
        if (plan.usage == TextureUsage::Normal) renormalise(next);
        const float alphaScale = cutoffByte > 0 ? coverageScale(next, cutoffByte, coverage) : 1.0f;
        encodeLevel(next, plan.usage, alphaScale, chain.data() + mipLevelOffset(t.width, t.height, level));
        cur.swap(next); // the next level is made from this one's unscaled float values
        w = nw;
        h = nh;
    }
    return chain;
}

void generateMipChain(Texture& t, const MipChainPlan& plan) { t.mips = buildMipChain(t, plan); }

MipChainPlan planFromEncoding(const Texture& t) {
    return {t.srgb ? TextureUsage::Color : TextureUsage::Linear, kNoAlphaTest};
}

std::vector<MipChainPlan> planMipChains(const Scene& scene) {
    const size_t n = scene.textures.size();
    struct Uses {
        bool normal = false, other = false, blended = false;
        float cutoff = kNoAlphaTest;
    };
    std::vector<Uses> uses(n);
    auto valid = [n](int t) { return t >= 0 && size_t(t) < n; };
    for (const Material& m : scene.materials) {
        if (valid(m.normalTexture)) uses[size_t(m.normalTexture)].normal = true;
        for (int t : {m.baseColorTexture, m.metallicRoughnessTexture, m.emissiveTexture, m.occlusionTexture})
            if (valid(t)) uses[size_t(t)].other = true;
        // The material extensions' maps (scene/material_extensions.h): the coat's normal map is a normal map.
        if (valid(m.ext.clearcoatNormalTexture)) uses[size_t(m.ext.clearcoatNormalTexture)].normal = true;
        for (int t : {m.ext.specularTexture, m.ext.specularColorTexture, m.ext.clearcoatTexture,
                      m.ext.clearcoatRoughnessTexture})
            if (valid(t)) uses[size_t(t)].other = true;
        if (!valid(m.baseColorTexture)) continue;
        Uses& u = uses[size_t(m.baseColorTexture)];
        if (m.alphaMode == AlphaMode::Blend) u.blended = true;
        // The test is texel alpha * baseColor.a >= alphaCutoff. A texture several masked materials share keeps the
        // first one's cutoff (glTF files rarely share a cut-out texture at two cutoffs); one whose test always
        // passes or always fails has nothing to keep.
        if (m.alphaMode == AlphaMode::Mask && u.cutoff == kNoAlphaTest && m.baseColor.a > 0.0f) {
            const float c = m.alphaCutoff / m.baseColor.a;
            if (c > 0.0f && c <= 1.0f) u.cutoff = c;
        }
    }
    std::vector<MipChainPlan> plans(n);
    for (size_t i = 0; i < n; ++i) {
        const Uses& u = uses[i];
        MipChainPlan& p = plans[i];
        // The encoding decides first: an sRGB texture is decoded by the sampler, so it must be averaged in linear
        // light whatever slot it fills. A linear one is a normal map only if every use is normalTexture: filtering
        // as data is right for metallic-roughness and merely unnormalised for a normal map (the shader normalises),
        // while renormalising would corrupt metallic-roughness texels, so a mixed use gets the plain filter.
        p.usage = scene.textures[i].srgb ? TextureUsage::Color
                  : u.normal && !u.other ? TextureUsage::Normal
                                         : TextureUsage::Linear;
        // Coverage scaling changes alpha, which a blended material shows as opacity: only textures no blended
        // material draws get it (opaque materials and emissive slots ignore alpha).
        p.alphaCutoff = u.blended ? kNoAlphaTest : u.cutoff;
    }
    return plans;
}

void generateMipChains(Scene& scene) {
    const std::vector<MipChainPlan> plans = planMipChains(scene);
    for (size_t i = 0; i < scene.textures.size(); ++i) {
        Texture& t = scene.textures[i];
        if (usesMipmaps(t) && !hasMipChain(t)) generateMipChain(t, plans[i]);
    }
}

} // namespace breach
