#pragma once
// Key presses as GLFW delivers them, kept until the frame reads them. Dear ImGui 1.86 samples each key's
// state once a frame, so a press released before the next frame (a quick tap during a slow frame, as
// on lavapipe under load) would never be seen as pressed. These are read instead, so that every press
// of the viewer's own keys (Esc, P, R, S, F12) acts once.
#include <vector>

struct GLFWwindow;

namespace shadelab {

// Records the window's key presses. Call before ImGui's GLFW backend installs its callbacks: it
// chains to this one, so ImGui still sees every key. One window per process.
void watch_key_presses(GLFWwindow* window);
// The keys (GLFW_KEY_*) pressed since the last call, in order; auto-repeat is not a press.
std::vector<int> take_key_presses();

} // namespace shadelab
