// The window's input for the camera controller: what the GLFW callbacks gather between two frames (wheel, the F/P/H
// presses, dropped files) and the InputFrame made from it and the mouse and keys held at the frame.
#pragma once

#include "camera_control.h"

#include <string>
#include <vector>

struct GLFWwindow;

namespace breach::viewer {

// Input gathered by the GLFW callbacks between two frames.
struct WindowInput {
    double wheel = 0.0;
    bool pressF = false, pressP = false, pressH = false;
    std::vector<std::string> dropped;
};

// Installs the scroll, key and drop callbacks, which fill `input` (the window's user pointer) until the window goes.
void installWindowInput(GLFWwindow* window, WindowInput& input);

// A frame's input from the window: the cursor, buttons and keys held now and what the callbacks gathered (`input`,
// cleared for the next frame), dt seconds since the last frame. The cursor's delta is from the last read (0 in the
// first). What the panel adds (its "frame scene" button, whether ImGui wants the mouse or keyboard) is the caller's.
class InputReader {
public:
    InputFrame read(GLFWwindow* window, WindowInput& input, double dt);

private:
    bool started_ = false;
    glm::dvec2 lastCursor_{0.0};
};

} // namespace breach::viewer
