// The defaults the programs share (breach-headless, breach-viewer): the same file opens on the same view, drawn by
// the same renderer, whichever program opens it. Header-only, as common/cli.h.
#pragma once

#include "breach/render/view.h"
#include "breach/scene/scene.h"

#include <cstdint>
#include <string>

namespace breach::defaults {

// The renderer proper (render/capabilities.h); --renderer direct is the reference.
inline constexpr const char* kRenderer = "indirect";
// The scene's own first camera; a scene without one is framed (startView).
inline constexpr const char* kCamera = "gltf";
inline constexpr const char* kCameraFallback = "auto";
inline constexpr uint32_t kWidth = 1280, kHeight = 720;

// The view a program opens on: `camera` (makeViewFromArgument's argument: --camera, else kCamera). Where --camera was
// not given and the default cannot be had (a scene without a camera), kCameraFallback; a given one that cannot be
// had is false with why.
inline bool startView(const std::string& camera, bool cameraGiven, const Scene& scene, uint32_t width, uint32_t height,
                      View& out, std::string& why) {
    if (makeViewFromArgument(camera, scene, width, height, out, why)) return true;
    return !cameraGiven && makeViewFromArgument(kCameraFallback, scene, width, height, out, why);
}

} // namespace breach::defaults
