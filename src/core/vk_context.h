// The Vulkan instance, the chosen physical device, one logical device with one queue that
// does graphics, compute and transfer, and the validation-layer message counter.
// Headless: no surface is needed; the interactive app adds a swapchain on top of this.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace lpv {

struct ContextOptions {
    bool validation = false;        // enable VK_LAYER_KHRONOS_validation and count its messages
    std::string device;             // "" = auto (discrete GPU first, else any); a name substring or an index
    std::vector<const char*> instanceExtensions;  // extra, e.g. from glfwGetRequiredInstanceExtensions
    std::vector<const char*> deviceExtensions;    // extra, e.g. VK_KHR_swapchain
};

struct PhysicalDeviceInfo {
    VkPhysicalDevice handle = VK_NULL_HANDLE;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
};

class VulkanContext {
public:
    // Throws InputError when no usable device exists or the requested one is not found.
    explicit VulkanContext(const ContextOptions& options);
    ~VulkanContext();
    VulkanContext(const VulkanContext&) = delete;
    VulkanContext& operator=(const VulkanContext&) = delete;

    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    VkDeviceSize maxMemoryAllocationSize = 0;  // Vulkan 1.1: the largest single allocation
    std::string deviceName;
    std::string driverName;  // driver name and info, e.g. "llvmpipe Mesa 22.3.6"
    float timestampPeriodNs = 1.0f;

    // Validation messages of severity warning or error seen so far (tests require zero).
    uint32_t validationMessageCount() const { return validationMessages_.load(); }
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }

    uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;

    // Records and submits a command buffer and waits for it (uploads, readbacks, tests).
    template <typename Fn>
    void submitAndWait(Fn&& record) {
        VkCommandBuffer cmd = beginOneTimeCommands();
        record(cmd);
        endOneTimeCommands(cmd);
    }
    VkCommandBuffer beginOneTimeCommands();
    void endOneTimeCommands(VkCommandBuffer cmd);

    static std::vector<PhysicalDeviceInfo> listDevices(VkInstance instance);

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                        VkDebugUtilsMessageTypeFlagsEXT types,
                                                        const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                        void* user);
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    std::atomic<uint32_t> validationMessages_{0};
    VkFence oneTimeFence_ = VK_NULL_HANDLE;
};

}  // namespace lpv
