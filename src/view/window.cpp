#include "view/window.h"
#include "view/keys.h"

#include <chrono>
#include <cstdlib>
#include <cstring>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "gpu/edges.h"
#include "util/error.h"

namespace shadelab {
namespace {

void require_format(const Context& ctx, VkFormat format, VkFormatFeatureFlags features, const char* what) {
    VkFormatProperties p{};
    vkGetPhysicalDeviceFormatProperties(ctx.physical, format, &p);
    if ((p.optimalTilingFeatures & features) != features)
        throw EnvironmentError(std::string("this Vulkan device cannot ") + what);
}

void create_composite(ViewWindow& w) {
    const VkExtent2D e = w.swapchain.extent;
    w.composite = create_image(w.ctx, e, kCompositeFormat,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
    w.screenshot = create_buffer(w.ctx, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    set_overlay_target(w.ctx, w.overlay, w.composite);
}

VkImageBlit full_blit(VkExtent2D e, int32_t x0, int32_t x1) {
    VkImageBlit b{};
    b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    b.dstSubresource = b.srcSubresource;
    b.srcOffsets[0] = {x0, 0, 0};
    b.srcOffsets[1] = {x1, int32_t(e.height), 1};
    b.dstOffsets[0] = b.srcOffsets[0];
    b.dstOffsets[1] = b.srcOffsets[1];
    return b;
}

} // namespace

ViewWindow create_view_window(uint32_t width, uint32_t height, const std::string& device, bool validation) {
    // GLFW 3.3 on X11 would fail in glfwInit anyway; saying so first gives one clear line.
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland)) throw EnvironmentError("no display: set DISPLAY or use shadelab render");
    glfwSetErrorCallback([](int, const char*) {});  // failures are reported below, once, as exceptions
    if (!glfwInit()) throw EnvironmentError("no display: set DISPLAY or use shadelab render");

    ViewWindow w;
    try {
        if (!glfwVulkanSupported()) throw EnvironmentError("GLFW finds no Vulkan loader for windows");
        uint32_t count = 0;
        const char** names = glfwGetRequiredInstanceExtensions(&count);
        ContextOptions options{device, validation, {names, names + count}, {VK_KHR_SWAPCHAIN_EXTENSION_NAME}};
        w.ctx = create_context(options);
        // Before the window: X11 takes a side mod 65536, so a window of 100000 would come up 34464 wide,
        // and its swapchain past the device's limits. The window draws through a float target.
        check_target_size(w.ctx, width, height, sizeof(glm::vec4));

        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        w.window = glfwCreateWindow(int(width), int(height), "shadelab view", nullptr, nullptr);
        if (!w.window) throw EnvironmentError("no display: cannot open a window (set DISPLAY or use shadelab render)");
        watch_key_presses(w.window);  // before the overlay's ImGui backend, which chains to it
        require_format(w.ctx, kColorFormat, VK_FORMAT_FEATURE_BLIT_SRC_BIT, "blit from its float render target");
        require_format(w.ctx, kCompositeFormat,
                       VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT,
                       "blit to and draw into an RGBA8 image");
        VK_CHECK(glfwCreateWindowSurface(w.ctx.instance, w.window, nullptr, &w.surface));
        const VkExtent2D e = framebuffer_extent(w);
        w.swapchain = create_swapchain(w.ctx, w.surface, e.width, e.height);
        w.overlay = create_imgui_overlay(w.ctx, w.window, kCompositeFormat, uint32_t(w.swapchain.images.size()));
        create_composite(w);

        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = w.ctx.command_pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(w.ctx.device, &alloc, &w.cmd));
        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_CHECK(vkCreateFence(w.ctx.device, &fence, nullptr, &w.fence));
        VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_CHECK(vkCreateSemaphore(w.ctx.device, &sem, nullptr, &w.acquired));
    } catch (...) {
        destroy_view_window(w);
        throw;
    }
    return w;
}

void destroy_view_window(ViewWindow& w) {
    if (w.ctx.device) {
        vkDeviceWaitIdle(w.ctx.device);
        if (w.acquired) vkDestroySemaphore(w.ctx.device, w.acquired, nullptr);
        if (w.fence) vkDestroyFence(w.ctx.device, w.fence, nullptr);
        if (w.cmd) vkFreeCommandBuffers(w.ctx.device, w.ctx.command_pool, 1, &w.cmd);
        destroy_imgui_overlay(w.ctx, w.overlay);
        destroy_buffer(w.ctx, w.screenshot);
        destroy_image(w.ctx, w.composite);
        destroy_swapchain(w.ctx, w.swapchain);
    }
    if (w.surface) vkDestroySurfaceKHR(w.ctx.instance, w.surface, nullptr);
    if (w.ctx.instance) destroy_context(w.ctx);
    if (w.window) glfwDestroyWindow(w.window);
    glfwTerminate();
    w = ViewWindow{};
}

VkExtent2D framebuffer_extent(const ViewWindow& w) {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(w.window, &fw, &fh);
    return {uint32_t(fw > 0 ? fw : 0), uint32_t(fh > 0 ? fh : 0)};
}

void resize_view_window(ViewWindow& w) {
    vkDeviceWaitIdle(w.ctx.device);
    const VkExtent2D e = framebuffer_extent(w);
    Swapchain old = w.swapchain;
    w.swapchain = create_swapchain(w.ctx, w.surface, e.width, e.height, old.swapchain);
    destroy_swapchain(w.ctx, old);
    destroy_buffer(w.ctx, w.screenshot);
    destroy_image(w.ctx, w.composite);
    create_composite(w);
}

FrameStats draw_view_frame(ViewWindow& w, const ViewFrame& f) {
    FrameStats stats;
    const Context& ctx = w.ctx;
    const auto start = std::chrono::steady_clock::now();
    uint32_t index = 0;
    VkResult r = vkAcquireNextImageKHR(ctx.device, w.swapchain.swapchain, UINT64_MAX, w.acquired, VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        stats.out_of_date = true;
        return stats;
    }
    if (r != VK_SUBOPTIMAL_KHR) VK_CHECK(r);
    stats.out_of_date = r == VK_SUBOPTIMAL_KHR;

    VkCommandBuffer cmd = w.cmd;
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));

    // The one rendering path: the same record_frame as `shadelab render`, into the same float target.
    const Renderer& left = *f.left;
    const VkExtent2D e = w.composite.extent;
    record_frame(cmd, left.target, left.gpu, left.layout, left.pipeline, glm::vec3(left.scene.scene.background), &left.queries);
    if (f.heat) {
        const Renderer& ref = *f.reference;
        record_frame(cmd, ref.target, ref.gpu, ref.layout, ref.pipeline, glm::vec3(ref.scene.scene.background), &ref.queries);
        record_heat_map(ctx, cmd, *f.heat, left.target, ref.target, f.heat_range);
    } else {
        if (f.edges_left) record_edges(cmd, left.target, left.gpu, left.layout, f.edges_left);
        if (f.right) {
            record_frame(cmd, f.right->target, f.right->gpu, f.right->layout, f.right->pipeline,
                         glm::vec3(f.right->scene.scene.background), &f.right->queries);
            if (f.edges_right) record_edges(cmd, f.right->target, f.right->gpu, f.right->layout, f.edges_right);
        }
    }

    transition_image(cmd, w.composite.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    if (f.heat) {
        VkImageBlit b = full_blit(e, 0, int32_t(e.width));
        vkCmdBlitImage(cmd, f.heat->heat.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, w.composite.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       1, &b, VK_FILTER_NEAREST);
    } else {
        const int32_t split = f.right ? int32_t(std::lround(double(f.divider) * e.width)) : int32_t(e.width);
        if (split > 0) {
            VkImageBlit b = full_blit(e, 0, split);
            vkCmdBlitImage(cmd, left.target.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, w.composite.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b, VK_FILTER_NEAREST);
        }
        if (f.right && split < int32_t(e.width)) {
            VkImageBlit b = full_blit(e, split, int32_t(e.width));
            vkCmdBlitImage(cmd, f.right->target.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, w.composite.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b, VK_FILTER_NEAREST);
        }
    }
    if (f.ui) {
        transition_image(cmd, w.composite.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        record_imgui_overlay(cmd, w.overlay, f.ui);  // ends in TRANSFER_SRC_OPTIMAL
    } else {
        transition_image(cmd, w.composite.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    }

    // The acquire semaphore's wait is at the transfer stage, and this barrier chains to it.
    VkImage image = w.swapchain.images[index];
    transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    // A blit, not a copy: the swapchain may be BGRA while the composite is RGBA; the bytes stay the same.
    VkImageBlit b = full_blit(e, 0, int32_t(e.width));
    vkCmdBlitImage(cmd, w.composite.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b,
                   VK_FILTER_NEAREST);
    if (f.screenshot) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {e.width, e.height, 1};
        vkCmdCopyImageToBuffer(cmd, w.composite.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, w.screenshot.buffer, 1, &region);
        transfer_to_host_barrier(cmd);
    }
    transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
    VK_CHECK(vkEndCommandBuffer(cmd));

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = w.acquired;
    wait.stageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = w.swapchain.rendered[index];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    VK_CHECK(vkQueueSubmit2(ctx.queue, 1, &submit, w.fence));

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &w.swapchain.rendered[index];
    present.swapchainCount = 1;
    present.pSwapchains = &w.swapchain.swapchain;
    present.pImageIndices = &index;
    r = vkQueuePresentKHR(ctx.queue, &present);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) stats.out_of_date = true;
    else VK_CHECK(r);
    stats.presented = true;

    // One frame in flight: simple, and on a CPU device a second frame would only compete for the cores.
    VK_CHECK(vkWaitForFences(ctx.device, 1, &w.fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(ctx.device, 1, &w.fence));
    stats.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats.gpu_ms = read_queries(ctx, left.queries).gpu_ms;
    // No readback of its own: the frame's fence, which every frame waits for, covers the pass's result.
    if (f.heat) stats.heat_largest = read_largest_error(*f.heat);
    return stats;
}

ImageF screenshot_image(const ViewWindow& w) {
    const VkExtent2D e = w.composite.extent;
    ImageF out(int(e.width), int(e.height));
    const auto* bytes = static_cast<const uint8_t*>(w.screenshot.mapped);
    for (size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = glm::vec4(bytes[4 * i], bytes[4 * i + 1], bytes[4 * i + 2], bytes[4 * i + 3]) / 255.0f;
    return out;
}

} // namespace shadelab
