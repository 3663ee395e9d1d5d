// The Vulkan instance, device and queue, chosen so that CPU devices (lavapipe) are accepted.
#pragma once
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace shadelab {

struct ContextOptions {
    std::string device;       // "" = first discrete GPU, else the first device; a number = that index;
                              // otherwise the first device whose name contains it (case-insensitive)
    bool validation = false;  // the Khronos validation layer and a messenger that counts its messages
    std::vector<const char*> instance_extensions;  // e.g. the window system's, for the viewer
    std::vector<const char*> device_extensions;
};

struct Context {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queue_family = 0;
    VkCommandPool command_pool = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    // The largest single image or buffer the device can back: the least of its largest heap,
    // maxMemoryAllocationSize and maxBufferSize. Render targets are checked against it before they exist.
    VkDeviceSize max_allocation = 0;
    bool has_primitive_id = false;  // geometryShader: gl_PrimitiveID in fragment shaders
    bool has_statistics = false;    // pipelineStatisticsQuery
    // fragmentStoresAndAtomics and vertexPipelineStoresAndAtomics: the lighting probe's shaders write a
    // storage buffer (shaders/probe.glsl), and it needs has_primitive_id too.
    bool has_probe = false;
    // shaderFloat64 and shaderStorageImageExtendedFormats (rg32ui), which the metrics pass needs
    // (gpu/metrics_pass.h): enabled where the device has both.
    bool has_metrics_features = false;
};

// Throws EnvironmentError with one clear line if there is no Vulkan, no suitable device, or no such device.
Context create_context(const ContextOptions& options);
void destroy_context(Context& context);

// Validation messages (warnings and errors) seen by any context's messenger since the process started.
int validation_message_count();

// A size in messages: "2048 MiB", "64 KiB", in whole units so that a small limit (as in a test) does
// not read "0 MiB". What is needed rounds up and what is allowed down (`round_up` false), so that a
// need just past a limit never reads the same as it.
std::string bytes_text(VkDeviceSize bytes, bool round_up);

// Vulkan's names for a VkResult, for error messages.
const char* vk_result_name(VkResult result);

// Throws EnvironmentError naming the call, the source place and the VkResult when a call fails.
void vk_check(VkResult result, const char* call, const char* file, int line);
#define VK_CHECK(call) ::shadelab::vk_check((call), #call, __FILE__, __LINE__)

} // namespace shadelab
