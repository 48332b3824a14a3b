#include "core/vk_context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

#include "core/input_error.h"
#include "core/vk_check.h"

namespace lpv {

const char* vkResultName(VkResult result) {
    switch (result) {
#define LPV_RESULT_CASE(r) \
    case r:                \
        return #r;
        LPV_RESULT_CASE(VK_SUCCESS)
        LPV_RESULT_CASE(VK_NOT_READY)
        LPV_RESULT_CASE(VK_TIMEOUT)
        LPV_RESULT_CASE(VK_INCOMPLETE)
        LPV_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        LPV_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        LPV_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        LPV_RESULT_CASE(VK_ERROR_DEVICE_LOST)
        LPV_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        LPV_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        LPV_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        LPV_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        LPV_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        LPV_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        LPV_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        LPV_RESULT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
        LPV_RESULT_CASE(VK_SUBOPTIMAL_KHR)
        LPV_RESULT_CASE(VK_ERROR_SURFACE_LOST_KHR)
#undef LPV_RESULT_CASE
        default:
            return "VK_ERROR_(other)";
    }
}

namespace {

bool layerAvailable(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

std::string lowercase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

PhysicalDeviceInfo chooseDevice(const std::vector<PhysicalDeviceInfo>& devices, const std::string& request) {
    if (devices.empty()) throw InputError("no Vulkan device found (is mesa-vulkan-drivers installed?)");
    if (request.empty()) {
        return *std::min_element(devices.begin(), devices.end(), [](const auto& a, const auto& b) {
            return typeRank(a.type) < typeRank(b.type);
        });
    }
    bool numeric = std::all_of(request.begin(), request.end(), [](unsigned char c) { return std::isdigit(c); });
    if (numeric) {
        size_t index = std::stoul(request);
        if (index >= devices.size())
            throw InputError("--device " + request + ": only " + std::to_string(devices.size()) + " Vulkan device(s)");
        return devices[index];
    }
    for (const auto& d : devices)
        if (lowercase(d.name).find(lowercase(request)) != std::string::npos) return d;
    std::string names;
    for (const auto& d : devices) names += (names.empty() ? "" : ", ") + d.name;
    throw InputError("--device '" + request + "' matches no Vulkan device (have: " + names + ")");
}

}  // namespace

std::vector<PhysicalDeviceInfo> VulkanContext::listDevices(VkInstance instance) {
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> handles(count);
    vkEnumeratePhysicalDevices(instance, &count, handles.data());
    std::vector<PhysicalDeviceInfo> result;
    for (VkPhysicalDevice h : handles) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(h, &p);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;  // dynamic rendering and sync2 are core 1.3
        result.push_back({h, p.deviceName, p.deviceType});
    }
    return result;
}

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                            VkDebugUtilsMessageTypeFlagsEXT,
                                                            const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                            void* user) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        static_cast<VulkanContext*>(user)->validationMessages_++;
        std::fprintf(stderr, "validation: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

VulkanContext::VulkanContext(const ContextOptions& options) {
    std::vector<const char*> layers;
    std::vector<const char*> extensions = options.instanceExtensions;
    if (options.validation) {
        if (!layerAvailable("VK_LAYER_KHRONOS_validation"))
            throw InputError("--validate: VK_LAYER_KHRONOS_validation is not installed (vulkan-validationlayers)");
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    }
    VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                          .pApplicationName = "lpv",
                          .applicationVersion = 1,
                          .pEngineName = "lpv",
                          .engineVersion = 1,
                          .apiVersion = VK_API_VERSION_1_3};
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = debugCallback,
        .pUserData = this};
    // Synchronization validation too: the barriers come from the passes' declared uses
    // (resource_sync.h), and a missing declaration shows up as a hazard.
    const VkValidationFeatureEnableEXT enabledChecks[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT validationFeatures{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
                                               .pNext = &messengerInfo,
                                               .enabledValidationFeatureCount = 1,
                                               .pEnabledValidationFeatures = enabledChecks};
    VkInstanceCreateInfo instanceInfo{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                      .pNext = options.validation ? &validationFeatures : nullptr,
                                      .pApplicationInfo = &app,
                                      .enabledLayerCount = uint32_t(layers.size()),
                                      .ppEnabledLayerNames = layers.data(),
                                      .enabledExtensionCount = uint32_t(extensions.size()),
                                      .ppEnabledExtensionNames = extensions.data()};
    VkResult result = vkCreateInstance(&instanceInfo, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
        throw InputError("no Vulkan 1.3 driver available (vkCreateInstance: " + std::string(vkResultName(result)) + ")");
    VK_CHECK(result);
    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        VK_CHECK(create(instance, &messengerInfo, nullptr, &messenger_));
    }

    PhysicalDeviceInfo chosen = chooseDevice(listDevices(instance), options.device);
    physicalDevice = chosen.handle;
    vkGetPhysicalDeviceProperties(physicalDevice, &properties);
    vkGetPhysicalDeviceMemoryProperties(physicalDevice, &memoryProperties);
    deviceName = properties.deviceName;
    timestampPeriodNs = properties.limits.timestampPeriod;

    VkPhysicalDeviceVulkan11Properties vulkan11{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
    VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES, .pNext = &vulkan11};
    VkPhysicalDeviceProperties2 props2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
    vkGetPhysicalDeviceProperties2(physicalDevice, &props2);
    maxMemoryAllocationSize = vulkan11.maxMemoryAllocationSize;
    driverName = std::string(driver.driverName) + " " + driver.driverInfo;

    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice, &familyCount, families.data());
    queueFamily = UINT32_MAX;
    for (uint32_t i = 0; i < familyCount; ++i) {
        VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need && families[i].timestampValidBits > 0) {
            queueFamily = i;
            break;
        }
    }
    if (queueFamily == UINT32_MAX)
        throw InputError("Vulkan device '" + deviceName + "' has no graphics+compute queue with timestamps");

    VkPhysicalDeviceFeatures supported;
    vkGetPhysicalDeviceFeatures(physicalDevice, &supported);
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                      .queueFamilyIndex = queueFamily,
                                      .queueCount = 1,
                                      .pQueuePriorities = &priority};
    VkPhysicalDeviceVulkan13Features features13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                                .synchronization2 = VK_TRUE,
                                                .dynamicRendering = VK_TRUE};
    VkPhysicalDeviceVulkan12Features features12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                                .pNext = &features13};
    VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &features12};
    features.features.samplerAnisotropy = supported.samplerAnisotropy;
    features.features.imageCubeArray = supported.imageCubeArray;
    features.features.shaderInt16 = supported.shaderInt16;
    features.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
    // LPV injection sums in 64-bit fixed point with integer atomics: the sum does not depend on the
    // order of the additions, so the LPV is bit-for-bit repeatable (docs/LPV.md).
    features.features.shaderInt64 = supported.shaderInt64;
    {
        VkPhysicalDeviceVulkan12Features query{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
        VkPhysicalDeviceFeatures2 queryFeatures{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &query};
        vkGetPhysicalDeviceFeatures2(physicalDevice, &queryFeatures);
        features12.shaderBufferInt64Atomics = query.shaderBufferInt64Atomics;
    }
    std::vector<const char*> deviceExtensions = options.deviceExtensions;
    if (!supported.imageCubeArray)
        throw InputError("Vulkan device '" + deviceName + "' lacks imageCubeArray (needed for point-light shadows)");
    VkDeviceCreateInfo deviceInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                  .pNext = &features,
                                  .queueCreateInfoCount = 1,
                                  .pQueueCreateInfos = &queueInfo,
                                  .enabledExtensionCount = uint32_t(deviceExtensions.size()),
                                  .ppEnabledExtensionNames = deviceExtensions.data()};
    VK_CHECK(vkCreateDevice(physicalDevice, &deviceInfo, nullptr, &device));
    vkGetDeviceQueue(device, queueFamily, 0, &queue);

    VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                     .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                     .queueFamilyIndex = queueFamily};
    VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &commandPool));
    VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &oneTimeFence_));
}

VulkanContext::~VulkanContext() {
    if (device) {
        vkDeviceWaitIdle(device);
        vkDestroyFence(device, oneTimeFence_, nullptr);
        vkDestroyCommandPool(device, commandPool, nullptr);
        vkDestroyDevice(device, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance, messenger_, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
}

uint32_t VulkanContext::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const {
    for (uint32_t i = 0; i < memoryProperties.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memoryProperties.memoryTypes[i].propertyFlags & flags) == flags) return i;
    std::fprintf(stderr, "no Vulkan memory type with flags 0x%x\n", flags);
    std::abort();
}

VkCommandBuffer VulkanContext::beginOneTimeCommands() {
    VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                      .commandPool = commandPool,
                                      .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                      .commandBufferCount = 1};
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &cmd));
    VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                   .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    return cmd;
}

void VulkanContext::endOneTimeCommands(VkCommandBuffer cmd) {
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd};
    VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cmdInfo};
    VK_CHECK(vkQueueSubmit2(queue, 1, &submit, oneTimeFence_));
    VK_CHECK(vkWaitForFences(device, 1, &oneTimeFence_, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(device, 1, &oneTimeFence_));
    vkFreeCommandBuffers(device, commandPool, 1, &cmd);
}

}  // namespace lpv
