// The window's input: GLFW callbacks and the keys and buttons held at a frame.
#include "window_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace breach::viewer {

namespace {

WindowInput* inputOf(GLFWwindow* w) { return static_cast<WindowInput*>(glfwGetWindowUserPointer(w)); }

bool held(GLFWwindow* w, int key) { return glfwGetKey(w, key) == GLFW_PRESS; }

} // namespace

void installWindowInput(GLFWwindow* window, WindowInput& input) {
    glfwSetWindowUserPointer(window, &input);
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) { inputOf(w)->wheel += dy; });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        if (action != GLFW_PRESS) return;
        if (key == GLFW_KEY_F) inputOf(w)->pressF = true;
        if (key == GLFW_KEY_P) inputOf(w)->pressP = true;
        if (key == GLFW_KEY_H) inputOf(w)->pressH = true;
    });
    glfwSetDropCallback(window, [](GLFWwindow* w, int n, const char** paths) {
        for (int i = 0; i < n; ++i) inputOf(w)->dropped.push_back(paths[i]);
    });
}

InputFrame InputReader::read(GLFWwindow* window, WindowInput& input, double dt) {
    InputFrame in;
    double cx = 0, cy = 0;
    glfwGetCursorPos(window, &cx, &cy);
    in.cursor = glm::dvec2(cx, cy);
    if (!started_) lastCursor_ = in.cursor;
    started_ = true;
    in.cursorDelta = in.cursor - lastCursor_;
    lastCursor_ = in.cursor;
    in.wheel = input.wheel;
    in.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    in.middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    in.right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    in.shift = held(window, GLFW_KEY_LEFT_SHIFT) || held(window, GLFW_KEY_RIGHT_SHIFT);
    in.forward = held(window, GLFW_KEY_W);
    in.back = held(window, GLFW_KEY_S);
    in.leftKey = held(window, GLFW_KEY_A);
    in.rightKey = held(window, GLFW_KEY_D);
    in.up = held(window, GLFW_KEY_E);
    in.down = held(window, GLFW_KEY_Q);
    in.pressedFrame = input.pressF;
    in.pressedScreenshot = input.pressP;
    in.pressedToggleUi = input.pressH;
    in.dt = dt;
    input = WindowInput{};
    return in;
}

} // namespace breach::viewer
