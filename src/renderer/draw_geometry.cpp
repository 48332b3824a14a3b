#include "renderer/draw_geometry.h"

namespace lpv {

void setViewportAndScissor(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void drawGeometry(VkCommandBuffer cmd, const FrameData& frame, const GeometryPipelines& pipelines,
                  const std::vector<uint32_t>& draws, uint32_t viewIndex, uint32_t passIndex) {
    const GpuScene& g = *frame.gpuScene;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 0, 1, &g.sceneSet, 0, nullptr);
    vkCmdBindIndexBuffer(cmd, g.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    VkPipeline bound = VK_NULL_HANDLE;
    uint32_t boundMaterial = UINT32_MAX;
    for (uint32_t drawIndex : draws) {
        const Draw& d = frame.scene->draws[drawIndex];
        VkPipeline pipeline = g.materialDoubleSided[d.materialIndex] ? pipelines.doubleSided : pipelines.singleSided;
        if (pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound = pipeline;
        }
        if (d.materialIndex != boundMaterial) {
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 1, 1,
                                    &g.materialSets[d.materialIndex], 0, nullptr);
            boundMaterial = d.materialIndex;
        }
        gpu::DrawPushConstants push{d.transformIndex, d.materialIndex, viewIndex, passIndex};
        vkCmdPushConstants(cmd, pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push),
                           &push);
        vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
    }
}

}  // namespace lpv
