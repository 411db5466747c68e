// Screenshots: the target and the window's back buffer as PNGs.
#include "screenshot.h"

#include "breach/gl/loader.h"
#include "breach/image/image.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace breach::viewer {

std::string windowShotPath(const std::string& base) {
    return base.size() > 4 && base.substr(base.size() - 4) == ".png" ? base.substr(0, base.size() - 4) + ".ui.png"
                                                                      : base + ".ui.png";
}

Image readWindow(int width, int height) {
    Image img;
    img.width = uint32_t(width);
    img.height = uint32_t(height);
    std::vector<uint8_t> raw(size_t(width) * size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    img.rgba.resize(raw.size());
    const size_t row = size_t(width) * 4;
    for (int y = 0; y < height; ++y) std::copy_n(&raw[size_t(height - 1 - y) * row], row, &img.rgba[size_t(y) * row]);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}

bool writeScreenshots(const std::string& base, const RenderTarget& target, int width, int height, UiState& ui,
                      std::string& why) {
    const std::string uiPath = windowShotPath(base);
    const Image sceneImg = target.readColor();
    const Image windowImg = readWindow(width, height);
    const bool ok = writePng(base, sceneImg, why) && writePng(uiPath, windowImg, why);
    addLog(ui, ok ? "wrote " + base + " and " + uiPath : "error: " + why);
    if (!ok) std::fprintf(stderr, "error: screenshot: %s\n", why.c_str());
    return ok;
}

} // namespace breach::viewer
