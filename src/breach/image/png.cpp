// PNG through Debian's stb (libstb.a holds the implementations).
#include "breach/image/image.h"
#include "breach/image/format.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <chrono>
#include <functional>
#include <thread>

namespace breach {

bool writePng(const std::string& path, const Image& img, std::string& why) {
    if (img.width == 0 || img.height == 0 || img.rgba.size() != size_t(img.width) * img.height * 4) {
        why = path + ": image is empty or its size does not match its pixels";
        return false;
    }
    // A name no other writer picks (portable: no process id API needed): clock ticks and this thread's id.
    std::string tmp = path + ".tmp-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) +
                      "-" + std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
    if (!stbi_write_png(tmp.c_str(), int(img.width), int(img.height), 4, img.rgba.data(), int(img.width * 4))) {
        std::remove(tmp.c_str());
        why = path + ": cannot write PNG";
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        why = path + ": cannot rename the written PNG into place";
        return false;
    }
    return true;
}

// Only a PNG reaches stb: its other readers (PNM's header parser among them) are not for files we are handed.
static bool firstBytes(const std::string& path, unsigned char (&head)[8], size_t& got) {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    got = std::fread(head, 1, sizeof head, f);
    std::fclose(f);
    return true;
}

bool readPng(const std::string& path, Image& img, std::string& why) {
    int w = 0, h = 0, n = 0;
    unsigned char head[8] = {};
    size_t got = 0;
    if (firstBytes(path, head, got) && sniffImageFormat(head, got) != ImageFormat::Png) {
        why = path + ": not a PNG file";
        return false;
    }
    if (!stbi_info(path.c_str(), &w, &h, &n)) {
        why = path + ": not a readable image";
        return false;
    }
    if (w <= 0 || h <= 0 || w > 32768 || h > 32768) {
        why = path + ": image size " + std::to_string(w) + "x" + std::to_string(h) + " out of range";
        return false;
    }
    unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!px) {
        why = path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "decode failed");
        return false;
    }
    img.width = uint32_t(w);
    img.height = uint32_t(h);
    img.rgba.assign(px, px + size_t(w) * size_t(h) * 4);
    stbi_image_free(px);
    return true;
}

} // namespace breach
