#include "gpu/context.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <string>

#include "util/error.h"

namespace shadelab {
namespace {

std::atomic<int> g_validation_messages{0};

VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        ++g_validation_messages;
        std::fprintf(stderr, "validation: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool has_layer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info() {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = on_validation_message;
    return info;
}

// Picks the device as ContextOptions::device says. Only Vulkan 1.3 devices with a graphics queue qualify,
// since the renderer uses dynamic rendering and synchronization2 from the core.
VkPhysicalDevice pick_device(VkInstance instance, const std::string& wanted, uint32_t& queue_family) {
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance, &count, devices.data());
    if (devices.empty()) throw EnvironmentError("no Vulkan device found (is mesa-vulkan-drivers installed?)");

    auto graphics_family = [](VkPhysicalDevice d) -> int {
        uint32_t n = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(d, &n, nullptr);
        std::vector<VkQueueFamilyProperties> families(n);
        vkGetPhysicalDeviceQueueFamilyProperties(d, &n, families.data());
        for (uint32_t i = 0; i < n; ++i)
            if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return int(i);
        return -1;
    };
    auto usable = [&](VkPhysicalDevice d) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        return p.apiVersion >= VK_API_VERSION_1_3 && graphics_family(d) >= 0;
    };
    auto name_of = [](VkPhysicalDevice d) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        return std::string(p.deviceName);
    };

    VkPhysicalDevice chosen = VK_NULL_HANDLE;
    if (wanted.empty()) {
        for (VkPhysicalDevice d : devices) {
            VkPhysicalDeviceProperties p;
            vkGetPhysicalDeviceProperties(d, &p);
            if (usable(d) && p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) { chosen = d; break; }
        }
        if (!chosen)
            for (VkPhysicalDevice d : devices)
                if (usable(d)) { chosen = d; break; }
        if (!chosen) throw EnvironmentError("no Vulkan 1.3 device with a graphics queue found");
    } else if (std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); })) {
        // No more than 9 digits, so that stoul cannot overflow on a long run of them.
        const size_t index = wanted.size() > 9 ? devices.size() : std::stoul(wanted);
        if (index >= devices.size())
            throw EnvironmentError("--device " + wanted + ": no such Vulkan device index (indices run from 0 to " +
                                   std::to_string(devices.size() - 1) + ")");
        chosen = devices[index];
    } else {
        for (VkPhysicalDevice d : devices)
            if (lower(name_of(d)).find(lower(wanted)) != std::string::npos) { chosen = d; break; }
        if (!chosen) {
            std::string names;
            for (VkPhysicalDevice d : devices) names += (names.empty() ? "" : ", ") + name_of(d);
            throw EnvironmentError("--device " + wanted + ": no such Vulkan device (have: " + names + ")");
        }
    }
    if (!usable(chosen)) throw EnvironmentError("Vulkan device " + name_of(chosen) + " lacks Vulkan 1.3 or a graphics queue");
    queue_family = uint32_t(graphics_family(chosen));
    return chosen;
}

// A driver may accept an image or buffer and then fail to back it (lavapipe allocates at most 2 GiB
// at once), so the limit is read up front and a too-large --size is refused by name instead.
VkDeviceSize largest_allocation(VkPhysicalDevice physical, const VkPhysicalDeviceMemoryProperties& memory) {
    VkPhysicalDeviceVulkan13Properties v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES};
    VkPhysicalDeviceVulkan11Properties v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
    v11.pNext = &v13;
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &v11;
    vkGetPhysicalDeviceProperties2(physical, &props);
    VkDeviceSize heap = 0;
    for (uint32_t i = 0; i < memory.memoryHeapCount; ++i) heap = std::max(heap, memory.memoryHeaps[i].size);
    return std::min({heap, v11.maxMemoryAllocationSize, v13.maxBufferSize});
}

} // namespace

int validation_message_count() { return g_validation_messages.load(); }

std::string bytes_text(VkDeviceSize bytes, bool round_up) {
    const int shift = bytes >= (VkDeviceSize(1) << 20) ? 20 : 10;
    const VkDeviceSize units = (bytes + (round_up ? (VkDeviceSize(1) << shift) - 1 : 0)) >> shift;
    return std::to_string(units) + (shift == 20 ? " MiB" : " KiB");
}

const char* vk_result_name(VkResult result) {
    switch (result) {
#define NAME(r) case r: return #r
        NAME(VK_SUCCESS); NAME(VK_NOT_READY); NAME(VK_TIMEOUT); NAME(VK_INCOMPLETE);
        NAME(VK_ERROR_OUT_OF_HOST_MEMORY); NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY); NAME(VK_ERROR_INITIALIZATION_FAILED);
        NAME(VK_ERROR_DEVICE_LOST); NAME(VK_ERROR_MEMORY_MAP_FAILED); NAME(VK_ERROR_LAYER_NOT_PRESENT);
        NAME(VK_ERROR_EXTENSION_NOT_PRESENT); NAME(VK_ERROR_FEATURE_NOT_PRESENT); NAME(VK_ERROR_INCOMPATIBLE_DRIVER);
        NAME(VK_ERROR_TOO_MANY_OBJECTS); NAME(VK_ERROR_FORMAT_NOT_SUPPORTED); NAME(VK_ERROR_SURFACE_LOST_KHR);
        NAME(VK_ERROR_OUT_OF_DATE_KHR); NAME(VK_SUBOPTIMAL_KHR);
#undef NAME
    default: return "VK_ERROR_UNKNOWN";
    }
}

void vk_check(VkResult result, const char* call, const char* file, int line) {
    if (result == VK_SUCCESS) return;
    throw EnvironmentError(std::string(file) + ":" + std::to_string(line) + ": " + call + " failed: " + vk_result_name(result));
}

Context create_context(const ContextOptions& options) {
    Context ctx;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "shadelab";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> layers;
    std::vector<const char*> extensions = options.instance_extensions;
    if (options.validation) {
        if (!has_layer("VK_LAYER_KHRONOS_validation"))
            throw EnvironmentError("validation requested but VK_LAYER_KHRONOS_validation is not installed (apt-get install vulkan-validationlayers)");
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkDebugUtilsMessengerCreateInfoEXT debug = messenger_info();
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = options.validation ? &debug : nullptr;  // also reports problems in vkCreateInstance itself
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkResult r = vkCreateInstance(&info, nullptr, &ctx.instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
        throw EnvironmentError(std::string("no Vulkan driver available (") + vk_result_name(r) + "; is mesa-vulkan-drivers installed?)");
    VK_CHECK(r);

    try {
        if (options.validation) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(ctx.instance, "vkCreateDebugUtilsMessengerEXT"));
            VK_CHECK(create(ctx.instance, &debug, nullptr, &ctx.messenger));
        }
        ctx.physical = pick_device(ctx.instance, options.device, ctx.queue_family);
        vkGetPhysicalDeviceProperties(ctx.physical, &ctx.properties);
        vkGetPhysicalDeviceMemoryProperties(ctx.physical, &ctx.memory);
        ctx.max_allocation = largest_allocation(ctx.physical, ctx.memory);

        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(ctx.physical, &supported);
        ctx.has_primitive_id = supported.geometryShader;
        ctx.has_statistics = supported.pipelineStatisticsQuery;
        ctx.has_probe = supported.geometryShader && supported.fragmentStoresAndAtomics && supported.vertexPipelineStoresAndAtomics;
        ctx.has_metrics_features = supported.shaderFloat64 && supported.shaderStorageImageExtendedFormats;

        VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        v13.dynamicRendering = VK_TRUE;
        v13.synchronization2 = VK_TRUE;
        VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
        features.pNext = &v13;
        features.features.geometryShader = supported.geometryShader;
        features.features.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
        features.features.fillModeNonSolid = supported.fillModeNonSolid;
        features.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
        features.features.vertexPipelineStoresAndAtomics = supported.vertexPipelineStoresAndAtomics;
        features.features.shaderFloat64 = ctx.has_metrics_features;
        features.features.shaderStorageImageExtendedFormats = ctx.has_metrics_features;

        float priority = 1.0f;
        VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        queue.queueFamilyIndex = ctx.queue_family;
        queue.queueCount = 1;
        queue.pQueuePriorities = &priority;
        VkDeviceCreateInfo dinfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        dinfo.pNext = &features;
        dinfo.queueCreateInfoCount = 1;
        dinfo.pQueueCreateInfos = &queue;
        dinfo.enabledExtensionCount = uint32_t(options.device_extensions.size());
        dinfo.ppEnabledExtensionNames = options.device_extensions.data();
        VK_CHECK(vkCreateDevice(ctx.physical, &dinfo, nullptr, &ctx.device));
        vkGetDeviceQueue(ctx.device, ctx.queue_family, 0, &ctx.queue);

        VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pool.queueFamilyIndex = ctx.queue_family;
        VK_CHECK(vkCreateCommandPool(ctx.device, &pool, nullptr, &ctx.command_pool));
    } catch (...) {
        destroy_context(ctx);
        throw;
    }
    return ctx;
}

void destroy_context(Context& ctx) {
    if (ctx.device) {
        vkDeviceWaitIdle(ctx.device);
        if (ctx.command_pool) vkDestroyCommandPool(ctx.device, ctx.command_pool, nullptr);
        vkDestroyDevice(ctx.device, nullptr);
    }
    if (ctx.messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(ctx.instance, ctx.messenger, nullptr);
    }
    if (ctx.instance) vkDestroyInstance(ctx.instance, nullptr);
    ctx = Context{};
}

} // namespace shadelab
