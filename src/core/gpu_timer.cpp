#include "core/gpu_timer.h"

#include <algorithm>
#include <cassert>

#include "core/vk_check.h"
#include "core/vk_context.h"

namespace lpv {

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

GpuTimer::GpuTimer(VulkanContext& ctx, uint32_t maxScopes) : ctx_(ctx), maxScopes_(maxScopes) {
    VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                               .queryType = VK_QUERY_TYPE_TIMESTAMP,
                               .queryCount = maxScopes * 2};
    VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &pool_));
}

GpuTimer::~GpuTimer() { vkDestroyQueryPool(ctx_.device, pool_, nullptr); }

void GpuTimer::reset(VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, pool_, 0, maxScopes_ * 2);
    names_.clear();
    open_ = -1;
}

void GpuTimer::begin(VkCommandBuffer cmd, const std::string& name) {
    assert(open_ < 0 && "GPU timer scopes do not nest");
    assert(names_.size() < maxScopes_);
    open_ = int(names_.size());
    names_.push_back(name);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, uint32_t(open_) * 2);
}

void GpuTimer::end(VkCommandBuffer cmd) {
    assert(open_ >= 0);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, uint32_t(open_) * 2 + 1);
    open_ = -1;
}

void GpuTimer::collect(bool record) {
    lastFrame_.clear();
    if (names_.empty()) return;
    std::vector<uint64_t> stamps(names_.size() * 2);
    VK_CHECK(vkGetQueryPoolResults(ctx_.device, pool_, 0, uint32_t(stamps.size()), stamps.size() * sizeof(uint64_t),
                                   stamps.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (size_t i = 0; i < names_.size(); ++i) {
        double ms = double(stamps[2 * i + 1] - stamps[2 * i]) * ctx_.timestampPeriodNs * 1e-6;
        lastFrame_.push_back({names_[i], ms});
    }
    // The frame time is the span from the first pass's start to the last pass's end.
    double spanMs = double(stamps.back() - stamps.front()) * ctx_.timestampPeriodNs * 1e-6;
    lastFrame_.push_back({"frame", spanMs});
    if (!record) return;
    for (const auto& [name, ms] : lastFrame_) {
        if (!history_.count(name)) order_.push_back(name);
        history_[name].push_back(ms);
    }
}

std::vector<TimingSummary> GpuTimer::summaries() const {
    std::vector<TimingSummary> result;
    for (const std::string& name : order_) {
        const std::vector<double>& v = history_.at(name);
        result.push_back({name, median(v), *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()),
                          v.size()});
    }
    return result;
}

}  // namespace lpv
