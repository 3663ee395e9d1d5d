// The viewer's window and what it adds on the GPU around the shared frame: the swapchain, an 8-bit
// composite image, the ImGui overlay, and the host copy of the picture for screenshots.
#pragma once
#include <cstdint>
#include <string>

#include "gpu/imgui_overlay.h"
#include "gpu/metrics_pass.h"
#include "gpu/swapchain.h"
#include "image/image.h"
#include "render/renderer.h"

struct GLFWwindow;
struct ImDrawData;

namespace shadelab {

// The composite is R8G8B8A8_UNORM, not sRGB: the float target is blitted in (round to nearest, the same
// numbers as `render --encoding linear`), ImGui draws over it, and it is blitted to the swapchain image
// and, for a screenshot, copied to `screenshot`. So a screenshot is exactly the picture presented.
inline constexpr VkFormat kCompositeFormat = VK_FORMAT_R8G8B8A8_UNORM;

struct ViewWindow {
    GLFWwindow* window = nullptr;
    Context ctx;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    Swapchain swapchain;
    Image composite;
    Buffer screenshot;  // composite.extent, 4 bytes a pixel
    ImguiOverlay overlay;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE;  // one frame in flight: reused once the fence has passed
};

// Opens a width x height window (EnvironmentError "no display: ..." without one), creates the Vulkan
// context with the window system's extensions (`device` and `validation` as for render), the swapchain,
// the composite and the ImGui overlay.
ViewWindow create_view_window(uint32_t width, uint32_t height, const std::string& device, bool validation);
void destroy_view_window(ViewWindow& w);

// The window's framebuffer size now; 0 x 0 while minimised.
VkExtent2D framebuffer_extent(const ViewWindow& w);
// Recreates the swapchain, composite and screenshot buffer for the current framebuffer size.
void resize_view_window(ViewWindow& w);

struct ViewFrame {
    const Renderer* left = nullptr;   // required: drawn over the whole width, or left of the divider
    const Renderer* right = nullptr;  // split view: drawn right of the divider
    float divider = 0.5f;             // fraction of the width
    VkPipeline edges_left = VK_NULL_HANDLE;   // "show edges": gpu/edges.h pipelines for each side, or none
    VkPipeline edges_right = VK_NULL_HANDLE;
    // The heat map instead of the picture: `left` against `reference`, both drawn in this frame and their
    // difference made by `heat` (record_heat_map in gpu/metrics_pass.h), `heat_range` at the bar's top.
    const Renderer* reference = nullptr;
    MetricsPass* heat = nullptr;
    float heat_range = 0.1f;
    ImDrawData* ui = nullptr;         // nullptr: no overlay pass at all (--hide-ui)
    bool screenshot = false;          // also copy the composite to w.screenshot
};

struct FrameStats {
    double cpu_ms = 0;       // recording, submission and the fence wait
    double gpu_ms = 0;       // the left renderer's timestamps
    float heat_largest = 0;  // with the heat map: this frame's largest difference, read once its fence has passed
    bool out_of_date = false;  // the swapchain needs resize_view_window before the next frame
    bool presented = false;
};

// Records both record_frame calls (or the variant's, the reference's and the heat map) and the composite,
// submits, presents and waits for the frame.
// The renderers' targets must have the composite's extent.
FrameStats draw_view_frame(ViewWindow& w, const ViewFrame& frame);

// The composite as copied by the last frame with `screenshot` set, as linear floats (byte / 255).
ImageF screenshot_image(const ViewWindow& w);

} // namespace shadelab
