// The interactive app's window: a GLFW window, its Vulkan surface and swapchain, Dear ImGui's
// GLFW and Vulkan backends, and the per-frame copy of the renderer's display image into the
// swapchain with the panels drawn over it. The renderer itself knows nothing of the window
// (one renderer, two front ends: `lpv render` reads the same image back).
//
// Order of construction: GlfwWindow first (it tells the Vulkan instance which surface
// extensions it needs), then the VulkanContext, then the WindowPresenter.
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/vk_resources.h"
#include "renderer/host_image.h"

struct GLFWwindow;

namespace lpv {

class VulkanContext;
class Renderer;

class GlfwWindow {
public:
    // Throws InputError ("no display ...") when GLFW cannot open a window.
    GlfwWindow(uint32_t width, uint32_t height, const std::string& title);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return window_; }
    std::vector<const char*> instanceExtensions() const;
    bool shouldClose() const;
    // The framebuffer size in pixels (0 x 0 while minimised).
    void framebufferSize(uint32_t& width, uint32_t& height) const;

private:
    GLFWwindow* window_ = nullptr;
};

// How the comparison with a reference is drawn over the frame (view_app.cpp fills the image).
struct Overlay {
    const Image* image = nullptr;  // RGBA8, the frame's size; null = no overlay
    float splitFraction = 1.0f;    // the overlay covers x >= splitFraction * width
};

class WindowPresenter {
public:
    WindowPresenter(VulkanContext& ctx, GlfwWindow& window, bool vsync);
    ~WindowPresenter();
    WindowPresenter(const WindowPresenter&) = delete;
    WindowPresenter& operator=(const WindowPresenter&) = delete;

    // Starts the panels' frame (ImGui::NewFrame); draw them between this and present().
    void beginUi();
    // Blits the renderer's display image (and the overlay, if any) into the next swapchain image,
    // draws the panels and presents. Recreates the swapchain when it is out of date or the window
    // changed size; returns false when nothing was presented (minimised, out of date).
    // `captureWindow`: the presented image is also read back into `lastCapture()`.
    bool present(Renderer& renderer, const Overlay& overlay, bool captureWindow);
    const HostImage& lastCapture() const { return capture_; }

    void setVsync(bool vsync);
    bool vsync() const { return vsync_; }

private:
    void createSwapchain();
    void destroySwapchain();

    VulkanContext& ctx_;
    GlfwWindow& window_;
    bool vsync_ = true;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_B8G8R8A8_UNORM;
    VkExtent2D extent_{0, 0};
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkFramebuffer> framebuffers_;
    VkRenderPass uiPass_ = VK_NULL_HANDLE;  // Dear ImGui 1.86's Vulkan backend draws in a render pass
    VkDescriptorPool uiPool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkSemaphore acquired_ = VK_NULL_HANDLE;
    std::vector<VkSemaphore> rendered_;  // one per swapchain image: presentation may hold it
    Buffer captureBuffer_;
    HostImage capture_;
    bool needsRecreate_ = false;
};

}  // namespace lpv
