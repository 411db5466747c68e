// Strict JSON: the SAX key checker and message quoting.
#include "breach/strictjson/strict_json.h"

#include <algorithm>

namespace breach::strictjson {

std::string escaped(const std::string& text, size_t maxBytes) {
    size_t n = std::min(text.size(), maxBytes);
    while (n < text.size() && n > 0 && (uint8_t(text[n]) & 0xC0) == 0x80) --n;
    std::string out;
    for (size_t i = 0; i < n; ++i) {
        const uint8_t u = uint8_t(text[i]);
        if (u < 0x20 || u == 0x7f) {
            static const char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[u >> 4];
            out += kHex[u & 15];
        } else {
            out += char(u);
        }
    }
    if (n < text.size()) out += "...";
    return out;
}

bool KeyChecker::start_object(std::size_t) {
    if (!element()) return false;
    stack_.emplace_back(true);
    return true;
}

bool KeyChecker::key(string_t& key) {
    Frame& f = stack_.back();
    f.key = key;
    if (!f.keys.insert(key).second) {
        errorPath = path();
        errorWhy = "duplicate key";
        return false;
    }
    return true;
}

bool KeyChecker::end_object() {
    stack_.pop_back();
    return true;
}

bool KeyChecker::start_array(std::size_t) {
    if (!element()) return false;
    stack_.emplace_back(false);
    return true;
}

bool KeyChecker::end_array() {
    stack_.pop_back();
    return true;
}

bool KeyChecker::parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, ..." -> "parse error at line 1, ..."
    const std::string what = e.what();
    const size_t bracket = what.find("] ");
    errorPath = "json";
    // It quotes the last token, which may be most of the file: cut.
    errorWhy = escaped(bracket == std::string::npos ? what : what.substr(bracket + 2), 240);
    return false;
}

bool KeyChecker::element() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    if (++values_ > maxValues_) {
        errorPath = "json";
        errorWhy = "more than " + std::to_string(maxValues_) + " values" + limitNote_;
        return false;
    }
    return true;
}

std::string KeyChecker::path() const {
    std::string p;
    for (const Frame& f : stack_) p = f.object ? member(p, escaped(f.key)) : p + "[" + std::to_string(f.index) + "]";
    return p;
}

bool validUtf8(const uint8_t* p, size_t n) {
    size_t i = 0;
    while (i < n) {
        const uint8_t c = p[i];
        if (c < 0x80) {
            ++i;
            continue;
        }
        size_t len = 0;
        uint32_t cp = 0, min = 0;
        if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1F, min = 0x80;
        else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0F, min = 0x800;
        else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07, min = 0x10000;
        else return false;
        if (len > n - i) return false;
        for (size_t k = 1; k < len; ++k) {
            if ((p[i + k] & 0xC0) != 0x80) return false;
            cp = cp << 6 | (p[i + k] & 0x3F);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
        i += len;
    }
    return true;
}

} // namespace breach::strictjson
