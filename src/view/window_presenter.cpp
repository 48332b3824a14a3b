#include "view/window_presenter.h"

#include <algorithm>
#include <cstring>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "core/input_error.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "renderer/renderer.h"

namespace lpv {

namespace {

void checkUiResult(VkResult result) {
    if (result != VK_SUCCESS) throw std::runtime_error(std::string("Dear ImGui's Vulkan backend: ") + vkResultName(result));
}

// Blits the columns [x0, x1) of `source` (TRANSFER_SRC) into the same columns of the
// destination, scaled to its size (they differ for a frame or two while the window resizes).
void blitColumns(VkCommandBuffer cmd, const Image& source, VkImage destination, VkExtent2D extent, float x0, float x1) {
    const int32_t sw = int32_t(source.extent.width), sh = int32_t(source.extent.height);
    const int32_t s0 = int32_t(x0 * float(sw)), s1 = int32_t(x1 * float(sw));
    const int32_t d0 = int32_t(x0 * float(extent.width)), d1 = int32_t(x1 * float(extent.width));
    if (s1 <= s0 || d1 <= d0) return;
    VkImageBlit region{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                       .srcOffsets = {{s0, 0, 0}, {s1, sh, 1}},
                       .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                       .dstOffsets = {{d0, 0, 0}, {d1, int32_t(extent.height), 1}}};
    vkCmdBlitImage(cmd, source.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, destination, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, VK_FILTER_NEAREST);
}

}  // namespace

GlfwWindow::GlfwWindow(uint32_t width, uint32_t height, const std::string& title) {
    if (!glfwInit()) {
        const char* description = nullptr;
        glfwGetError(&description);
        throw InputError(std::string("view: no display (GLFW: ") + (description ? description : "cannot initialise") +
                         "); set DISPLAY or run under xvfb-run");
    }
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw InputError("view: GLFW finds no Vulkan loader with surface support");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window_) {
        const char* description = nullptr;
        glfwGetError(&description);
        glfwTerminate();
        throw InputError(std::string("view: cannot open a window (GLFW: ") + (description ? description : "unknown") + ")");
    }
}

GlfwWindow::~GlfwWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<const char*> GlfwWindow::instanceExtensions() const {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    return std::vector<const char*>(names, names + count);
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_); }

void GlfwWindow::framebufferSize(uint32_t& width, uint32_t& height) const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    width = uint32_t(std::max(w, 0));
    height = uint32_t(std::max(h, 0));
}

WindowPresenter::WindowPresenter(VulkanContext& ctx, GlfwWindow& window, bool vsync) : ctx_(ctx), window_(window), vsync_(vsync) {
    VK_CHECK(glfwCreateWindowSurface(ctx.instance, window.handle(), nullptr, &surface_));
    VkBool32 presentable = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice, ctx.queueFamily, surface_, &presentable));
    if (!presentable) throw InputError("view: the Vulkan device cannot present to this window (" + ctx.deviceName + ")");

    // UNORM, not SRGB: the display image already holds display-encoded values (as frame.png).
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, surface_, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, surface_, &count, formats.data());
    auto unorm = std::find_if(formats.begin(), formats.end(), [](const VkSurfaceFormatKHR& f) {
        return f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM;
    });
    if (unorm == formats.end()) throw InputError("view: the window offers no 8-bit UNORM swapchain format");
    format_ = unorm->format;

    VkAttachmentDescription attachment{.format = format_,
                                       .samples = VK_SAMPLE_COUNT_1_BIT,
                                       .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,  // the blitted frame stays under the panels
                                       .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                       .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                       .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                       .initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                       .finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};
    VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS, .colorAttachmentCount = 1, .pColorAttachments = &colour};
    VkSubpassDependency dependency{.srcSubpass = VK_SUBPASS_EXTERNAL,
                                   .dstSubpass = 0,
                                   .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                   .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT};
    VkRenderPassCreateInfo passInfo{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                                    .attachmentCount = 1,
                                    .pAttachments = &attachment,
                                    .subpassCount = 1,
                                    .pSubpasses = &subpass,
                                    .dependencyCount = 1,
                                    .pDependencies = &dependency};
    VK_CHECK(vkCreateRenderPass(ctx.device, &passInfo, nullptr, &uiPass_));

    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                        .flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT,
                                        .maxSets = 16,
                                        .poolSizeCount = 1,
                                        .pPoolSizes = sizes};
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &uiPool_));

    VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                      .commandPool = ctx.commandPool,
                                      .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                      .commandBufferCount = 1};
    VK_CHECK(vkAllocateCommandBuffers(ctx.device, &alloc, &cmd_));
    VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO, .flags = VK_FENCE_CREATE_SIGNALED_BIT};
    VK_CHECK(vkCreateFence(ctx.device, &fenceInfo, nullptr, &fence_));
    VkSemaphoreCreateInfo semaphoreInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VK_CHECK(vkCreateSemaphore(ctx.device, &semaphoreInfo, nullptr, &acquired_));

    createSwapchain();

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to wherever the app was started
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    ImGui_ImplVulkan_InitInfo info{.Instance = ctx.instance,
                                   .PhysicalDevice = ctx.physicalDevice,
                                   .Device = ctx.device,
                                   .QueueFamily = ctx.queueFamily,
                                   .Queue = ctx.queue,
                                   .PipelineCache = VK_NULL_HANDLE,
                                   .DescriptorPool = uiPool_,
                                   .Subpass = 0,
                                   .MinImageCount = 2,
                                   .ImageCount = uint32_t(images_.size()),
                                   .MSAASamples = VK_SAMPLE_COUNT_1_BIT,
                                   .Allocator = nullptr,
                                   .CheckVkResultFn = checkUiResult};
    ImGui_ImplVulkan_Init(&info, uiPass_);
    ctx.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

WindowPresenter::~WindowPresenter() {
    vkDeviceWaitIdle(ctx_.device);
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    destroySwapchain();
    destroyBuffer(ctx_, captureBuffer_);
    vkDestroySemaphore(ctx_.device, acquired_, nullptr);
    vkDestroyFence(ctx_.device, fence_, nullptr);
    vkFreeCommandBuffers(ctx_.device, ctx_.commandPool, 1, &cmd_);
    vkDestroyDescriptorPool(ctx_.device, uiPool_, nullptr);
    vkDestroyRenderPass(ctx_.device, uiPass_, nullptr);
    vkDestroySurfaceKHR(ctx_.instance, surface_, nullptr);
}

void WindowPresenter::createSwapchain() {
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physicalDevice, surface_, &caps));
    uint32_t width = 0, height = 0;
    window_.framebufferSize(width, height);
    if (caps.currentExtent.width != UINT32_MAX) {
        extent_ = caps.currentExtent;
    } else {
        extent_ = {std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width),
                   std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    }
    if (extent_.width == 0 || extent_.height == 0) return;  // minimised: no swapchain until restored

    uint32_t modeCount = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physicalDevice, surface_, &modeCount, nullptr);
    std::vector<VkPresentModeKHR> modes(modeCount);
    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physicalDevice, surface_, &modeCount, modes.data());
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;  // always available: vsync
    if (!vsync_) {
        for (VkPresentModeKHR candidate : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
            if (std::find(modes.begin(), modes.end(), candidate) != modes.end()) {
                mode = candidate;
                break;
            }
    }
    uint32_t imageCount = std::max(caps.minImageCount + 1, 2u);
    if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);
    VkSwapchainCreateInfoKHR info{.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
                                  .surface = surface_,
                                  .minImageCount = imageCount,
                                  .imageFormat = format_,
                                  .imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR,
                                  .imageExtent = extent_,
                                  .imageArrayLayers = 1,
                                  .imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                                VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                  .preTransform = caps.currentTransform,
                                  .compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR,
                                  .presentMode = mode,
                                  .clipped = VK_TRUE};
    if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)) info.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    VK_CHECK(vkCreateSwapchainKHR(ctx_.device, &info, nullptr, &swapchain_));
    uint32_t count = 0;
    vkGetSwapchainImagesKHR(ctx_.device, swapchain_, &count, nullptr);
    images_.resize(count);
    vkGetSwapchainImagesKHR(ctx_.device, swapchain_, &count, images_.data());
    VkSemaphoreCreateInfo semaphoreInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkImage image : images_) {
        VkImageViewCreateInfo viewInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                       .image = image,
                                       .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                       .format = format_,
                                       .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        VkImageView view;
        VK_CHECK(vkCreateImageView(ctx_.device, &viewInfo, nullptr, &view));
        views_.push_back(view);
        VkFramebufferCreateInfo fbInfo{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                                       .renderPass = uiPass_,
                                       .attachmentCount = 1,
                                       .pAttachments = &view,
                                       .width = extent_.width,
                                       .height = extent_.height,
                                       .layers = 1};
        VkFramebuffer framebuffer;
        VK_CHECK(vkCreateFramebuffer(ctx_.device, &fbInfo, nullptr, &framebuffer));
        framebuffers_.push_back(framebuffer);
        VkSemaphore semaphore;
        VK_CHECK(vkCreateSemaphore(ctx_.device, &semaphoreInfo, nullptr, &semaphore));
        rendered_.push_back(semaphore);
    }
}

void WindowPresenter::destroySwapchain() {
    for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(ctx_.device, f, nullptr);
    for (VkImageView v : views_) vkDestroyImageView(ctx_.device, v, nullptr);
    for (VkSemaphore s : rendered_) vkDestroySemaphore(ctx_.device, s, nullptr);
    framebuffers_.clear();
    views_.clear();
    rendered_.clear();
    images_.clear();
    if (swapchain_) vkDestroySwapchainKHR(ctx_.device, swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

void WindowPresenter::setVsync(bool vsync) {
    if (vsync == vsync_) return;
    vsync_ = vsync;
    needsRecreate_ = true;
}

void WindowPresenter::beginUi() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

bool WindowPresenter::present(Renderer& renderer, const Overlay& overlay, bool captureWindow) {
    ImGui::Render();
    VK_CHECK(vkWaitForFences(ctx_.device, 1, &fence_, VK_TRUE, UINT64_MAX));
    uint32_t width = 0, height = 0;
    window_.framebufferSize(width, height);
    if (needsRecreate_ || !swapchain_ || width != extent_.width || height != extent_.height) {
        vkDeviceWaitIdle(ctx_.device);
        destroySwapchain();
        createSwapchain();
        needsRecreate_ = false;
        if (!swapchain_) return false;  // minimised
    }
    uint32_t index = 0;
    VkResult acquired = vkAcquireNextImageKHR(ctx_.device, swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        needsRecreate_ = true;
        return false;
    }
    if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);
    VK_CHECK(vkResetFences(ctx_.device, 1, &fence_));

    VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                   .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    const Image& display = renderer.displayAsTransferSource(cmd_);
    VkImage target = images_[index];
    colorImageBarrier(cmd_, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const float split = overlay.image ? std::clamp(overlay.splitFraction, 0.0f, 1.0f) : 1.0f;
    blitColumns(cmd_, display, target, extent_, 0.0f, split);
    if (overlay.image) blitColumns(cmd_, *overlay.image, target, extent_, split, 1.0f);
    colorImageBarrier(cmd_, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderPassBeginInfo passBegin{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                                    .renderPass = uiPass_,
                                    .framebuffer = framebuffers_[index],
                                    .renderArea = {{0, 0}, extent_}};
    vkCmdBeginRenderPass(cmd_, &passBegin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd_);
    vkCmdEndRenderPass(cmd_);
    const VkDeviceSize captureBytes = VkDeviceSize(extent_.width) * extent_.height * 4;
    if (captureWindow) {
        if (captureBuffer_.size < captureBytes) {
            destroyBuffer(ctx_, captureBuffer_);
            captureBuffer_ = createBuffer(ctx_, captureBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "the window capture");
        }
        colorImageBarrier(cmd_, target, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy copy{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = {extent_.width, extent_.height, 1}};
        vkCmdCopyImageToBuffer(cmd_, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, captureBuffer_.buffer, 1, &copy);
        colorImageBarrier(cmd_, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE);
    }
    VK_CHECK(vkEndCommandBuffer(cmd_));

    VkSemaphoreSubmitInfo wait{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                               .semaphore = acquired_,
                               .stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT};
    VkSemaphoreSubmitInfo signal{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                 .semaphore = rendered_[index],
                                 .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
    VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd_};
    VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                         .waitSemaphoreInfoCount = 1,
                         .pWaitSemaphoreInfos = &wait,
                         .commandBufferInfoCount = 1,
                         .pCommandBufferInfos = &cmdInfo,
                         .signalSemaphoreInfoCount = 1,
                         .pSignalSemaphoreInfos = &signal};
    VK_CHECK(vkQueueSubmit2(ctx_.queue, 1, &submit, fence_));
    VkPresentInfoKHR presentInfo{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                                 .waitSemaphoreCount = 1,
                                 .pWaitSemaphores = &rendered_[index],
                                 .swapchainCount = 1,
                                 .pSwapchains = &swapchain_,
                                 .pImageIndices = &index};
    VkResult presented = vkQueuePresentKHR(ctx_.queue, &presentInfo);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) needsRecreate_ = true;
    else VK_CHECK(presented);

    if (captureWindow) {
        VK_CHECK(vkWaitForFences(ctx_.device, 1, &fence_, VK_TRUE, UINT64_MAX));
        capture_ = HostImage{extent_.width, extent_.height, 4, std::vector<float>(size_t(extent_.width) * extent_.height * 4)};
        const auto* bytes = static_cast<const uint8_t*>(captureBuffer_.mapped);
        const bool bgra = format_ == VK_FORMAT_B8G8R8A8_UNORM;
        for (size_t i = 0; i < size_t(extent_.width) * extent_.height; ++i)
            for (int c = 0; c < 4; ++c) {
                const int source = bgra && c < 3 ? 2 - c : c;
                capture_.pixels[i * 4 + size_t(c)] = bytes[i * 4 + size_t(source)] / 255.0f;
            }
    }
    return true;
}

}  // namespace lpv
