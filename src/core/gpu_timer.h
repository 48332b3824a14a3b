// Named per-pass GPU timers from timestamp queries. Each frame: reset(), then begin/end pairs
// around passes (names in the order the frame records them), then collect() after the
// frame's fence. Times accumulate per name across frames for median/min/max statistics.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace lpv {

class VulkanContext;

struct TimingSummary {
    std::string name;
    double medianMs = 0, minMs = 0, maxMs = 0;
    size_t samples = 0;
};

double median(std::vector<double> values);

class GpuTimer {
public:
    GpuTimer(VulkanContext& ctx, uint32_t maxScopes = 64);
    ~GpuTimer();

    void reset(VkCommandBuffer cmd);
    void begin(VkCommandBuffer cmd, const std::string& name);
    void end(VkCommandBuffer cmd);
    // Reads this frame's queries; adds them to the history when `record` is true.
    void collect(bool record);

    // Times of the last collected frame, by scope, in recording order.
    const std::vector<std::pair<std::string, double>>& lastFrame() const { return lastFrame_; }
    // Statistics over all recorded frames, in first-seen order; "frame" is the whole command buffer.
    std::vector<TimingSummary> summaries() const;

private:
    VulkanContext& ctx_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    uint32_t maxScopes_;
    std::vector<std::string> names_;
    std::vector<std::string> order_;
    std::map<std::string, std::vector<double>> history_;
    std::vector<std::pair<std::string, double>> lastFrame_;
    int open_ = -1;
};

}  // namespace lpv
