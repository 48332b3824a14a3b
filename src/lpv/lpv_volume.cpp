#include "lpv/lpv_volume.h"

#include <cassert>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "core/input_error.h"
#include "core/vk_context.h"
#include "lpv_types.h"

namespace lpv {

namespace {

constexpr VkBufferUsageFlags kUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// The SH grids and the geometry are also read through texel views (lpv_volume.h).
Buffer createTexelBuffer(VulkanContext& ctx, VkDeviceSize bytes, const std::string& what) {
    return createVec4TexelBuffer(ctx, bytes, kUsage, what);
}

void upload(VulkanContext& ctx, const std::vector<std::pair<const Buffer*, std::vector<glm::vec4>>>& items) {
    std::vector<Buffer> staging;
    for (const auto& [target, data] : items) {
        assert(data.size() * sizeof(glm::vec4) == target->size);
        Buffer buffer = createBuffer(ctx, target->size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        std::memcpy(buffer.mapped, data.data(), target->size);
        staging.push_back(buffer);
    }
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        barrierBeforeTransfer(cmd);
        for (size_t i = 0; i < items.size(); ++i) {
            VkBufferCopy region{0, 0, items[i].first->size};
            vkCmdCopyBuffer(cmd, staging[i].buffer, items[i].first->buffer, 1, &region);
        }
        barrierAfterTransfer(cmd);
    });
    for (Buffer& buffer : staging) destroyBuffer(ctx, buffer);
}

std::vector<std::vector<glm::vec4>> readback(VulkanContext& ctx, const std::vector<const Buffer*>& buffers) {
    std::vector<std::vector<glm::vec4>> result;
    for (const Buffer* b : buffers) {
        std::vector<uint8_t> bytes = readbackBuffer(ctx, *b);
        std::vector<glm::vec4> data(bytes.size() / sizeof(glm::vec4));
        std::memcpy(data.data(), bytes.data(), bytes.size());
        result.push_back(std::move(data));
    }
    return result;
}

}  // namespace

uint64_t LpvVolume::shBytes() const {
    return propagation[0].size + propagation[1].size + accumulated.size + lookupGrid.size;
}

uint64_t LpvVolume::geometryBytes() const { return geometry.size + reflectance.size; }

uint64_t LpvVolume::injectionBufferBytes() const { return lightInjection.size + geometryInjection.size; }

std::string lpvVolumeName(int size, int bins) {
    return "an LPV light volume (" + std::to_string(size) + "^3 cells, lpv.cells, x " + std::to_string(bins) +
           " normal bins)";
}

LpvVolumeSizes lpvVolumeSizes(int size, int bins) {
    const uint64_t cells = uint64_t(size) * size * size;
    const uint64_t shCell = 3 * sizeof(glm::vec4);  // three channels of 2-band SH
    const uint64_t accumulatedSlots = bins > 1 ? 1 + bins : 1;
    return LpvVolumeSizes{.propagation = bins * cells * shCell,
                          .accumulated = accumulatedSlots * cells * shCell,
                          .lookupGrid = bins * cells * 2 * sizeof(glm::uvec4),
                          .geometry = cells * sizeof(gpu::LpvBlocking),
                          .reflectance = cells * sizeof(glm::vec4),
                          .lightInjection = bins * cells * 3 * 4 * sizeof(int64_t),
                          .geometryInjection = LPV_SURFEL_SOURCES * cells * LPV_GEOMETRY_SUM_VALUES * sizeof(int64_t)};
}

LpvVolume createLpvVolume(VulkanContext& ctx, int size, int bins) {
    if (size < 2) throw InputError("lpv grid size " + std::to_string(size) + ": must be at least 2");
    if (bins != 1 && bins != LPV_NORMAL_BINS)
        throw InputError("lpv light volumes per cascade " + std::to_string(bins) + ": must be 1 or " +
                         std::to_string(LPV_NORMAL_BINS));
    LpvVolume volume;
    volume.size = size;
    volume.bins = bins;
    const LpvVolumeSizes bytes = lpvVolumeSizes(size, bins);
    const std::string what = lpvVolumeName(size, bins);
    for (Buffer& b : volume.propagation) b = createTexelBuffer(ctx, bytes.propagation, what);
    volume.accumulated = createTexelBuffer(ctx, bytes.accumulated, what);
    volume.lookupGrid = createBuffer(ctx, bytes.lookupGrid, kUsage | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, false, what);
    createTexelView(ctx, volume.lookupGrid, VK_FORMAT_R32G32B32A32_UINT, sizeof(glm::uvec4));
    volume.geometry = createTexelBuffer(ctx, bytes.geometry, "an LPV geometry volume");
    volume.reflectance = createTexelBuffer(ctx, bytes.reflectance, "an LPV geometry volume");
    volume.lightInjection = createBuffer(ctx, bytes.lightInjection, kUsage, false, what);
    volume.geometryInjection = createBuffer(ctx, bytes.geometryInjection, kUsage, false, "an LPV geometry volume");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        for (const Buffer* b : {&volume.propagation[0], &volume.propagation[1], &volume.accumulated, &volume.lookupGrid,
                                &volume.geometry, &volume.reflectance, &volume.lightInjection, &volume.geometryInjection})
            if (b->buffer) vkCmdFillBuffer(cmd, b->buffer, 0, VK_WHOLE_SIZE, 0);
        barrierAfterTransfer(cmd);
    });
    return volume;
}

void destroyLpvVolume(VulkanContext& ctx, LpvVolume& volume) {
    for (Buffer* b : {&volume.propagation[0], &volume.propagation[1], &volume.accumulated, &volume.lookupGrid,
                      &volume.geometry, &volume.reflectance, &volume.lightInjection, &volume.geometryInjection})
        if (b->buffer) destroyBuffer(ctx, *b);
    volume = {};
}

void uploadShGrids(VulkanContext& ctx, const Buffer& buffer, const std::vector<ShGrid>& slots) {
    assert(!slots.empty());
    const size_t cells = slots[0].channels[0].size();
    std::vector<glm::vec4> interleaved(slots.size() * cells * 3);
    for (size_t s = 0; s < slots.size(); ++s)
        for (size_t i = 0; i < cells; ++i)
            for (int c = 0; c < 3; ++c) interleaved[(s * cells + i) * 3 + c] = slots[s].channels[c][i];
    upload(ctx, {{&buffer, std::move(interleaved)}});
}

void uploadShGrid(VulkanContext& ctx, const Buffer& buffer, const ShGrid& grid) { uploadShGrids(ctx, buffer, {grid}); }

ShGrid readbackShGrid(VulkanContext& ctx, const Buffer& buffer, const GridPlacement& placement, int slot) {
    std::vector<glm::vec4> interleaved = std::move(readback(ctx, {&buffer})[0]);
    ShGrid grid(placement);
    const size_t cells = grid.channels[0].size();
    assert(interleaved.size() >= (size_t(slot) + 1) * cells * 3);
    for (size_t i = 0; i < cells; ++i)
        for (int c = 0; c < 3; ++c) grid.channels[c][i] = interleaved[(slot * cells + i) * 3 + c];
    return grid;
}

ShGrid readbackLookupGrid(VulkanContext& ctx, const LpvVolume& volume, const GridPlacement& placement, int slot) {
    assert(volume.size == placement.size && slot >= 0 && slot < volume.bins);
    const std::vector<uint8_t> bytes = readbackBuffer(ctx, volume.lookupGrid);
    std::vector<glm::uvec4> texels(bytes.size() / sizeof(glm::uvec4));
    std::memcpy(texels.data(), bytes.data(), bytes.size());
    ShGrid grid(placement);
    const size_t cells = grid.channels[0].size();
    auto halves = [](uint32_t lowHigh0, uint32_t lowHigh1) {
        return glm::vec4(glm::unpackHalf2x16(lowHigh0), glm::unpackHalf2x16(lowHigh1));
    };
    for (size_t i = 0; i < cells; ++i) {
        const glm::uvec4 a = texels[(size_t(slot) * cells + i) * 2];
        const glm::uvec4 b = texels[(size_t(slot) * cells + i) * 2 + 1];
        grid.channels[0][i] = halves(a.x, a.y);
        grid.channels[1][i] = halves(a.z, a.w);
        grid.channels[2][i] = halves(b.x, b.y);
    }
    return grid;
}

void uploadGeometryGrid(VulkanContext& ctx, const LpvVolume& volume, const GeometryGrid& geometry) {
    assert(volume.size == geometry.placement.size);
    std::vector<glm::vec4> blocking;
    blocking.reserve(geometry.blocking.size() * 2);
    for (const gpu::LpvBlocking& cell : geometry.blocking) {
        blocking.push_back(cell.diagonal);
        blocking.push_back(cell.offDiagonal);
    }
    upload(ctx, {{&volume.geometry, std::move(blocking)}, {&volume.reflectance, geometry.reflectance}});
}

GeometryGrid readbackGeometryGrid(VulkanContext& ctx, const LpvVolume& volume, const GridPlacement& placement) {
    assert(volume.size == placement.size);
    GeometryGrid geometry(placement);
    std::vector<std::vector<glm::vec4>> data = readback(ctx, {&volume.geometry, &volume.reflectance});
    assert(data[0].size() == 2 * geometry.blocking.size());
    for (size_t i = 0; i < geometry.blocking.size(); ++i) geometry.blocking[i] = {data[0][2 * i], data[0][2 * i + 1]};
    geometry.reflectance = std::move(data[1]);
    return geometry;
}

}  // namespace lpv
