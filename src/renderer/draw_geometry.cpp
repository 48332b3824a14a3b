#include "renderer/draw_geometry.h"

#include "core/vk_context.h"

namespace lpv {

GeometryPipelines createGeometryPipelines(VulkanContext& ctx, const GpuScene& scene, GraphicsPipelineDesc desc,
                                          VkDescriptorSetLayout extraSet, bool cullBackFaces, bool pointsAndLines) {
    std::vector<VkDescriptorSetLayout> sets = {scene.sceneSetLayout, scene.materialSetLayout};
    if (extraSet) sets.push_back(extraSet);
    GeometryPipelines p;
    p.layout = createPipelineLayout(ctx, sets, sizeof(gpu::DrawPushConstants),
                                    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
    desc.layout = p.layout;
    if (pointsAndLines) {
        GraphicsPipelineDesc variant = desc;
        variant.cullMode = VK_CULL_MODE_NONE;
        variant.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
        p.lines = createGraphicsPipeline(ctx, variant);
        variant.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
        p.points = createGraphicsPipeline(ctx, variant);
    }
    desc.cullMode = cullBackFaces ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
    p.singleSided = createGraphicsPipeline(ctx, desc);
    if (!cullBackFaces) {
        p.doubleSided = p.singleSided;
        return p;
    }
    desc.cullMode = VK_CULL_MODE_NONE;
    p.doubleSided = createGraphicsPipeline(ctx, desc);
    return p;
}

void destroyGeometryPipelines(VulkanContext& ctx, GeometryPipelines& p) {
    if (p.doubleSided != p.singleSided) vkDestroyPipeline(ctx.device, p.doubleSided, nullptr);
    if (p.unmasked) vkDestroyPipeline(ctx.device, p.unmasked, nullptr);
    if (p.lines) vkDestroyPipeline(ctx.device, p.lines, nullptr);
    if (p.points) vkDestroyPipeline(ctx.device, p.points, nullptr);
    vkDestroyPipeline(ctx.device, p.singleSided, nullptr);
    vkDestroyPipelineLayout(ctx.device, p.layout, nullptr);
    p = {};
}

VkRenderingAttachmentInfo colorAttachment(const Image& image, bool clear) {
    return VkRenderingAttachmentInfo{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                     .imageView = image.view,
                                     .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                     .loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD,
                                     .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                     .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 0.0f}}}};
}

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
        if (pipelines.unmasked && !g.materialMasked[d.materialIndex]) pipeline = pipelines.unmasked;
        if (d.topology == Topology::Lines) pipeline = pipelines.lines;
        if (d.topology == Topology::Points) pipeline = pipelines.points;
        if (pipeline == VK_NULL_HANDLE) continue;  // shadow maps and RSMs: points and lines are not surfaces
        if (pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound = pipeline;
        }
        if (d.materialIndex != boundMaterial) {
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 1, 1,
                                    &g.materialSets[d.materialIndex], 0, nullptr);
            boundMaterial = d.materialIndex;
        }
        gpu::DrawPushConstants push{d.transformIndex, d.materialIndex, viewIndex,
                                    d.topology == Topology::Triangles ? passIndex : DRAW_PASS_POINTS_AND_LINES};
        vkCmdPushConstants(cmd, pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push),
                           &push);
        vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
    }
}

}  // namespace lpv
