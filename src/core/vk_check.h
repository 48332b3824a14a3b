// VK_CHECK: a failed Vulkan call is a programmer or driver error, so it is loud: it prints the
// file, line, call and VkResult name, then aborts. User-input errors use InputError instead.
#pragma once

#include <cstdio>
#include <cstdlib>

#include <vulkan/vulkan.h>

namespace lpv {
const char* vkResultName(VkResult result);
}

#define VK_CHECK(call)                                                                      \
    do {                                                                                    \
        VkResult vkCheckResult_ = (call);                                                   \
        if (vkCheckResult_ != VK_SUCCESS) {                                                 \
            std::fprintf(stderr, "%s:%d: %s failed: %s\n", __FILE__, __LINE__, #call,       \
                         ::lpv::vkResultName(vkCheckResult_));                              \
            std::abort();                                                                   \
        }                                                                                   \
    } while (0)
