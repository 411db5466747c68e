// Command-line helpers the programs share (breach-headless, breach-viewer, breach-bench): the one-line error of the
// CLI contract ("error: <what>: <why>", returning the exit code), the loop that reads the arguments, and strict
// number parsing. Header-only, no library.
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

// The programs' one way of walking argv, so that each reads an argument the same way: --help or -h prints `usage`
// on stdout and exits 0; flag(arg) takes an option without a value (true: it was one); an argument that is no
// option (no "--") goes to positional(arg); any other option takes the next argument as its value,
// option(arg, value), and is "<arg>: needs a value" (exit code 2) where none is left. positional and option
// return 0 or an exit code; the first that is not 0 ends the loop and is returned.
template <class Flag, class Positional, class Option>
int readArgs(int argc, char** argv, const std::string& usage, Flag flag, Positional positional, Option option) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::fputs(usage.c_str(), stdout);
            std::exit(0);
        }
        if (flag(arg)) continue;
        int rc = 0;
        if (arg.rfind("--", 0) != 0) rc = positional(arg);
        else if (i + 1 >= argc) rc = fail(2, arg, "needs a value");
        else rc = option(arg, std::string(argv[++i]));
        if (rc) return rc;
    }
    return 0;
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
