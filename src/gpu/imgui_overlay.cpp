#include "gpu/imgui_overlay.h"

#include <array>
#include <cstdio>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "util/error.h"

namespace shadelab {
namespace {

// ImGui's backend cannot propagate an exception through its C-style callback; the failing call is
// reported, and the validation layer (on in the tests) reports what follows from it.
void check_imgui_vk(VkResult r) {
    if (r != VK_SUCCESS) std::fprintf(stderr, "shadelab: ImGui Vulkan call failed: %s\n", vk_result_name(r));
}

VkRenderPass create_overlay_pass(const Context& ctx, VkFormat format) {
    VkAttachmentDescription color{};
    color.format = format;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // the scene is already there
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    std::array<VkSubpassDependency, 2> deps{};
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &color;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = uint32_t(deps.size());
    info.pDependencies = deps.data();
    VkRenderPass pass;
    VK_CHECK(vkCreateRenderPass(ctx.device, &info, nullptr, &pass));
    return pass;
}

} // namespace

ImguiOverlay create_imgui_overlay(const Context& ctx, GLFWwindow* window, VkFormat format, uint32_t image_count) {
    ImguiOverlay o;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working folder: runs stay reproducible
    ImGui::StyleColorsDark();
    o.initialised = true;
    try {
        // Callbacks installed: ImGui chains any set before it, and the viewer reads input through ImGui's IO.
        ImGui_ImplGlfw_InitForVulkan(window, true);
        o.render_pass = create_overlay_pass(ctx, format);
        std::array<VkDescriptorPoolSize, 1> sizes{{{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8}}};
        VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        pool.maxSets = 8;
        pool.poolSizeCount = uint32_t(sizes.size());
        pool.pPoolSizes = sizes.data();
        VK_CHECK(vkCreateDescriptorPool(ctx.device, &pool, nullptr, &o.pool));

        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = ctx.instance;
        info.PhysicalDevice = ctx.physical;
        info.Device = ctx.device;
        info.QueueFamily = ctx.queue_family;
        info.Queue = ctx.queue;
        info.DescriptorPool = o.pool;
        info.MinImageCount = image_count < 2 ? 2 : image_count;
        info.ImageCount = info.MinImageCount;
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        info.CheckVkResultFn = check_imgui_vk;
        if (!ImGui_ImplVulkan_Init(&info, o.render_pass)) throw EnvironmentError("ImGui's Vulkan backend failed to start");
        o.vulkan_backend = true;
        immediate_submit(ctx, [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
        ImGui_ImplVulkan_DestroyFontUploadObjects();
    } catch (...) {
        destroy_imgui_overlay(ctx, o);
        throw;
    }
    return o;
}

void destroy_imgui_overlay(const Context& ctx, ImguiOverlay& o) {
    if (!o.initialised) return;
    vkDeviceWaitIdle(ctx.device);
    if (o.vulkan_backend) ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    if (o.framebuffer) vkDestroyFramebuffer(ctx.device, o.framebuffer, nullptr);
    if (o.pool) vkDestroyDescriptorPool(ctx.device, o.pool, nullptr);
    if (o.render_pass) vkDestroyRenderPass(ctx.device, o.render_pass, nullptr);
    o = ImguiOverlay{};
}

void set_overlay_target(const Context& ctx, ImguiOverlay& o, const Image& composite) {
    if (o.framebuffer) vkDestroyFramebuffer(ctx.device, o.framebuffer, nullptr);
    o.framebuffer = VK_NULL_HANDLE;
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = o.render_pass;
    info.attachmentCount = 1;
    info.pAttachments = &composite.view;
    info.width = composite.extent.width;
    info.height = composite.extent.height;
    info.layers = 1;
    VK_CHECK(vkCreateFramebuffer(ctx.device, &info, nullptr, &o.framebuffer));
    o.extent = composite.extent;
}

void record_imgui_overlay(VkCommandBuffer cmd, const ImguiOverlay& o, ImDrawData* data) {
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = o.render_pass;
    begin.framebuffer = o.framebuffer;
    begin.renderArea = {{0, 0}, o.extent};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    if (data) ImGui_ImplVulkan_RenderDrawData(data, cmd);
    vkCmdEndRenderPass(cmd);
}

} // namespace shadelab
