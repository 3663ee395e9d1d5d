#include "view/keys.h"

#include <GLFW/glfw3.h>

namespace shadelab {
namespace {

std::vector<int> g_presses;  // the one window's, since the last take_key_presses()

void on_key(GLFWwindow*, int key, int, int action, int) {
    if (action == GLFW_PRESS) g_presses.push_back(key);
}

} // namespace

void watch_key_presses(GLFWwindow* window) {
    g_presses.clear();
    glfwSetKeyCallback(window, on_key);
}

std::vector<int> take_key_presses() {
    std::vector<int> out;
    out.swap(g_presses);
    return out;
}

} // namespace shadelab
