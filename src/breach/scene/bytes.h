// Bytes a Scene holds: its own (a std::vector) or borrowed, read-only, from memory that something it keeps alive
// owns (a package's file mapping: loadPackage hands textures and pre-encoded vertices out this way, so loading a
// package copies none of them). Reading is the same either way; changing goes through owned(), which copies a
// borrowed view into owned storage first, so a change never reaches the mapping or another Scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

namespace breach {

class Bytes {
public:
    Bytes() = default;
    Bytes(std::vector<uint8_t> owned) : owned_(std::move(owned)) {} // NOLINT: implicit, as the vector it replaces
    Bytes(std::initializer_list<uint8_t> bytes) : owned_(bytes) {}

    // size bytes at data, valid while keeper lives (each copy of the Bytes keeps it alive); nothing is copied.
    static Bytes borrow(const uint8_t* data, size_t size, std::shared_ptr<const void> keeper) {
        Bytes b;
        if (size == 0) return b;
        b.view_ = data;
        b.viewSize_ = size;
        b.keeper_ = std::move(keeper);
        return b;
    }

    const uint8_t* data() const { return view_ ? view_ : owned_.data(); }
    size_t size() const { return view_ ? viewSize_ : owned_.size(); }
    bool empty() const { return size() == 0; }
    bool borrowed() const { return view_ != nullptr; }
    const uint8_t* begin() const { return data(); }
    const uint8_t* end() const { return data() + size(); }
    uint8_t operator[](size_t i) const { return data()[i]; }

    // The bytes as a vector to change (a borrowed view becomes an owned copy first).
    std::vector<uint8_t>& owned() {
        if (view_) {
            owned_.assign(view_, view_ + viewSize_);
            view_ = nullptr;
            viewSize_ = 0;
            keeper_.reset();
        }
        return owned_;
    }
    std::vector<uint8_t> toVector() const { return std::vector<uint8_t>(begin(), end()); }
    void clear() { *this = Bytes(); }
    void resize(size_t n) { owned().resize(n); }
    void assign(size_t n, uint8_t value) { owned().assign(n, value); }
    void assign(const uint8_t* first, const uint8_t* last) { owned().assign(first, last); }

    friend bool operator==(const Bytes& a, const Bytes& b) {
        return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size()) == 0);
    }
    friend bool operator!=(const Bytes& a, const Bytes& b) { return !(a == b); }
    friend bool operator==(const Bytes& a, const std::vector<uint8_t>& b) {
        return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size()) == 0);
    }
    friend bool operator==(const std::vector<uint8_t>& a, const Bytes& b) { return b == a; }

private:
    std::vector<uint8_t> owned_;
    const uint8_t* view_ = nullptr;
    size_t viewSize_ = 0;
    std::shared_ptr<const void> keeper_;
};

} // namespace breach
