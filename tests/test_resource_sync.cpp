// ResourceSync: the barriers derived from declared uses. Each step states the barriers it must add
// (or not) and the layout the image is left in; the suite runs with synchronization validation,
// so a barrier the tracker leaves out also fails TearDown.
#include <gtest/gtest.h>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "render_test_util.h"

namespace {

using lpv::test::GpuSuite;
namespace uses = lpv::uses;

class ResourceSyncTest : public GpuSuite {
protected:
    // Barriers one use() adds.
    static uint64_t barriersFor(lpv::ResourceSync& sync, std::initializer_list<lpv::ImageUse> images,
                                std::initializer_list<lpv::BufferUse> buffers = {}) {
        const uint64_t before = sync.barrierCount();
        ctx_->submitAndWait([&](VkCommandBuffer cmd) { sync.use(cmd, images, buffers); });
        return sync.barrierCount() - before;
    }
};

TEST_F(ResourceSyncTest, ImageUsesGiveTransitionsAndHazardBarriersOnly) {
    lpv::Image image = lpv::createImage(*ctx_, {.format = VK_FORMAT_R16G16B16A16_SFLOAT,
                                                .extent = {8, 8, 1},
                                                .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                                         VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    lpv::ResourceSync sync;
    EXPECT_EQ(sync.layout(image), VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kColorAttachment}}), 1u);  // UNDEFINED -> attachment
    EXPECT_EQ(sync.layout(image), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kColorAttachment}}), 1u);  // write after write
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kSampled}}), 1u);          // transition, read after write
    EXPECT_EQ(sync.layout(image), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kSampled}}), 0u);  // read after read
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kStorageImageWrite}}), 1u);  // transition, write after read
    EXPECT_EQ(sync.layout(image), VK_IMAGE_LAYOUT_GENERAL);
    // Sampling in GENERAL after a storage write: no transition, but the write must be made visible.
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kSampledGeneral}}), 1u);
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kSampledGeneral}}), 0u);
    EXPECT_EQ(barriersFor(sync, {{&image, uses::kTransferSource}}), 1u);
    EXPECT_EQ(sync.layout(image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    lpv::destroyImage(*ctx_, image);
}

TEST_F(ResourceSyncTest, BufferUsesOrderWritesAndReads) {
    lpv::Buffer a = lpv::createBuffer(*ctx_, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    lpv::Buffer b = lpv::createBuffer(*ctx_, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
    lpv::ResourceSync sync;
    EXPECT_EQ(barriersFor(sync, {}, {{&a, uses::kStorageRead}}), 0u);   // nothing before it
    EXPECT_EQ(barriersFor(sync, {}, {{&a, uses::kStorageWrite}}), 1u);  // write after read
    EXPECT_EQ(barriersFor(sync, {}, {{&a, uses::kStorageRead}, {&b, uses::kStorageWrite}}), 1u);  // only a waits
    EXPECT_EQ(barriersFor(sync, {}, {{&a, uses::kStorageRead}}), 0u);   // already visible to compute reads
    EXPECT_EQ(barriersFor(sync, {}, {{&a, uses::kShaderRead}}), 1u);    // fragment reads are not yet
    EXPECT_EQ(barriersFor(sync, {}, {{&a, uses::kFill}}), 1u);          // a transfer write after reads
    EXPECT_EQ(barriersFor(sync, {}, {{&b, uses::kStorageReadWrite}}), 1u);
    EXPECT_EQ(barriersFor(sync, {}, {{&b, uses::kStorageReadWrite}}), 1u);  // each read-write waits for the last
    lpv::destroyBuffer(*ctx_, a);
    lpv::destroyBuffer(*ctx_, b);
}

TEST_F(ResourceSyncTest, ResourcesAreKeyedByCreationNotByHandle) {
    // A new image may get a destroyed one's handle; it must still start in UNDEFINED.
    lpv::ResourceSync sync;
    uint64_t previousId = 0;
    for (int i = 0; i < 3; ++i) {
        lpv::Image image = lpv::createImage(*ctx_, {.format = VK_FORMAT_R8G8B8A8_UNORM,
                                                    .extent = {4, 4, 1},
                                                    .usage = VK_IMAGE_USAGE_SAMPLED_BIT});
        EXPECT_NE(image.id, previousId);
        previousId = image.id;
        EXPECT_EQ(sync.layout(image), VK_IMAGE_LAYOUT_UNDEFINED);
        EXPECT_EQ(barriersFor(sync, {{&image, uses::kSampled}}), 1u);
        lpv::destroyImage(*ctx_, image);
    }
}

}  // namespace
