// Command-line helpers the programs share (breach-headless, breach-viewer): the one-line error of the CLI
// contract ("error: <what>: <why>", returning the exit code) and strict number parsing. Header-only, no library.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace breach::cli {

inline int fail(int code, const std::string& what, const std::string& why) {
    std::fprintf(stderr, "error: %s: %s\n", what.c_str(), why.c_str());
    return code;
}

// Digits only (no sign, no spaces), lo <= value <= hi.
inline bool parseUint(const std::string& s, uint32_t lo, uint32_t hi, uint32_t& out) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    unsigned long v = std::strtoul(s.c_str(), nullptr, 10);
    if (v < lo || v > hi) return false;
    out = uint32_t(v);
    return true;
}

// A plain decimal number ("1", "0.5", ".25"; no sign, exponent, spaces, inf or nan), lo <= value <= hi.
inline bool parseDecimal(const std::string& s, double lo, double hi, double& out) {
    if (s.empty() || s.size() > 16 || s.find_first_not_of("0123456789.") != std::string::npos ||
        s.find('.') != s.rfind('.') || s == ".")
        return false;
    const double v = std::strtod(s.c_str(), nullptr);
    if (!(v >= lo && v <= hi)) return false;
    out = v;
    return true;
}

// "WxH" with each side in lo..hi.
inline bool parseSize(const std::string& s, uint32_t lo, uint32_t hi, uint32_t& w, uint32_t& h) {
    size_t x = s.find('x');
    return x != std::string::npos && parseUint(s.substr(0, x), lo, hi, w) && parseUint(s.substr(x + 1), lo, hi, h);
}

// parseUint for 64-bit values: digits only, at most maxDigits of them (leading zeros count), lo <= value <= hi.
inline bool parseUint64(const std::string& s, uint64_t lo, uint64_t hi, uint64_t& out, size_t maxDigits = 19) {
    if (s.empty() || s.size() > maxDigits || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos)
        return false;
    unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
    if (v < lo || v > hi) return false;
    out = uint64_t(v);
    return true;
}

// parseSize with parseUint64's sides: "WxH", each side lo..hi in at most maxDigits digits.
inline bool parseSize64(const std::string& s, uint64_t lo, uint64_t hi, size_t maxDigits, uint64_t& w, uint64_t& h) {
    size_t x = s.find('x');
    return x != std::string::npos && parseUint64(s.substr(0, x), lo, hi, w, maxDigits) &&
           parseUint64(s.substr(x + 1), lo, hi, h, maxDigits);
}

} // namespace breach::cli
