// breach-viewer's screenshots: the scene alone is the offscreen target (as breach-headless reads it: equal to the
// headless frame); the window (the back buffer, read before the swap) is what the user sees, panel included.
#pragma once

#include "viewer_ui.h"

#include "breach/image/image.h"
#include "breach/render/target.h"

#include <string>

namespace breach::viewer {

// The window's file beside the scene's: out.png -> out.ui.png (other names get ".ui.png" appended).
std::string windowShotPath(const std::string& base);

// The back buffer of the current context's window, `width` x `height` pixels, rows top to bottom, alpha 255.
Image readWindow(int width, int height);

// Writes the target to `base` and the window to windowShotPath(base); says which in the log, or the error there and
// on stderr ("error: screenshot: <why>"). False when a file could not be written.
bool writeScreenshots(const std::string& base, const RenderTarget& target, int width, int height, UiState& ui,
                      std::string& why);

} // namespace breach::viewer
