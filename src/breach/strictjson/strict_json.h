// Strict JSON reading shared by the importers of user files (the scene-lights parser, the .breach package loader):
// a SAX pass before any DOM that reports syntax errors with nlohmann's text, duplicate keys (a DOM parse keeps the
// last one silently) by their path, and more values than allowed (which bounds the DOM's memory far below what the
// file size alone would: a 32 MiB array of zeros is 16 M values, ~0.5 GB as a DOM); and the quoting of file bytes
// in one-line messages. The SAX parser is iterative; callers cap the nesting before it runs.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace breach::strictjson {

// Bytes of the file quoted in a message, at most.
constexpr size_t kMaxQuoted = 64;

// Bytes of a file in a message: control bytes escaped as \xNN (a terminal must not interpret them), long text cut
// at a UTF-8 character boundary, with "...".
std::string escaped(const std::string& text, size_t maxBytes = kMaxQuoted);

// RFC 3629 UTF-8 (no overlong forms, no surrogates, at most U+10FFFF): what the JSON library accepts in strings, for
// names that travel outside JSON (the package's NAME section) and must read back as JSON can write them.
bool validUtf8(const uint8_t* p, size_t n);

// "path.key" ("key" at the top level).
inline std::string member(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// The first SAX pass. maxValues: JSON values allowed; limitNote: said after the limit in its message, e.g.
// " (32 per light allowed)". After a false from sax_parse, errorPath/errorWhy say where and why.
class KeyChecker : public nlohmann::json::json_sax_t {
public:
    explicit KeyChecker(uint64_t maxValues, std::string limitNote = {})
        : maxValues_(maxValues), limitNote_(std::move(limitNote)) {}
    std::string errorPath, errorWhy;

    bool null() override { return element(); }
    bool boolean(bool) override { return element(); }
    bool number_integer(number_integer_t) override { return element(); }
    bool number_unsigned(number_unsigned_t) override { return element(); }
    bool number_float(number_float_t, const string_t&) override { return element(); }
    bool string(string_t&) override { return element(); }
    bool binary(binary_t&) override { return element(); }
    bool start_object(std::size_t) override;
    bool key(string_t& key) override;
    bool end_object() override;
    bool start_array(std::size_t) override;
    bool end_array() override;
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override;

private:
    struct Frame {
        explicit Frame(bool isObject) : object(isObject) {}
        bool object = true;
        std::set<std::string> keys; // objects: keys seen so far
        std::string key;            // objects: the current key
        long index = -1;            // arrays: the current element
    };
    bool element();
    std::string path() const;
    std::vector<Frame> stack_;
    uint64_t values_ = 0, maxValues_;
    std::string limitNote_;
};

} // namespace breach::strictjson
