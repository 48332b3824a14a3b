// The SSDO GPU passes (src/passes/ssdo_*_pass, src/ssdo/ssdo_chain) on synthetic G-buffers
// (tests/ssdo_synthetic.h) against the CPU reference (src/ssdo/ssdo_reference.h), with the
// validation layer on (every test ends with zero messages).
//
// Tolerance of GPU against CPU (full resolution, no blur): both run the same float32 estimate
// with the same samples; the GPU stores RGBA16F (11 significant bits, relative error <= 2^-11)
// and its compiler may contract and reorder float operations, so a sample whose projection lands
// within rounding of a pixel border, or whose plane distance is within rounding of the bias, may
// be classified differently. Asserted: per value |gpu - cpu| <= 2e-3 * max(1, |cpu|) for at least
// 99 % of the pixels, and the mean absolute difference of visibility below 1e-3.
#include <gtest/gtest.h>

#include <glm/gtc/packing.hpp>

#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>

#include "core/gpu_timer.h"
#include "core/input_error.h"
#include "core/vk_context.h"
#include "core/vk_resources.h"
#include "passes/ssdo_blur_pass.h"
#include "passes/ssdo_pass.h"
#include "passes/ssdo_temporal_pass.h"
#include "render_test_util.h"
#include "ssdo/ssdo_chain.h"
#include "ssdo/ssdo_reference.h"
#include "ssdo_synthetic.h"

namespace {

constexpr double kPi = std::numbers::pi;

gpu::SH9Color skyAmbient() {
    // A sky-like SH9: brighter from above, bluish, with a band-2 term.
    gpu::SH9Color sh{};
    sh.c[0] = glm::vec3(0.6f, 0.8f, 1.2f) * float(std::sqrt(4.0 * kPi));
    sh.c[1] = glm::vec3(0.3f, 0.35f, 0.5f);
    sh.c[3] = glm::vec3(0.1f, 0.05f, 0.0f);
    sh.c[6] = glm::vec3(-0.05f);
    return sh;
}

struct GpuBuffers {
    lpv::Image depth, normal, light, albedo;
    lpv::SsdoSources sources() const {
        return {&depth, &normal, &light, &albedo};
    }
};

struct Readback {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec4> texels;
    glm::vec4 at(size_t i) const { return texels[i]; }
};

// The shared GPU suite (validation layer on, LPV_TEST_DEVICE or llvmpipe) with the SSDO pass.
class SsdoGpu : public lpv::test::GpuSuite {
protected:
    static void SetUpTestSuite() {
        GpuSuite::SetUpTestSuite();
        pass_.create(*ctx_, 16);
    }
    static void TearDownTestSuite() {
        pass_.destroy(*ctx_);
        GpuSuite::TearDownTestSuite();
    }

    // An image filled from host memory (left in TRANSFER_DST: the passes' declared uses move it on).
    static lpv::Image upload(const void* data, VkDeviceSize bytes, VkFormat format, uint32_t w, uint32_t h) {
        lpv::Image image = lpv::createImage(
            *ctx_, {.format = format, .extent = {w, h, 1}, .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
        lpv::Buffer staging = lpv::createBuffer(*ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        std::memcpy(staging.mapped, data, bytes);
        record([&](const lpv::PassRecorder& rec) {
            rec.use({{&image, lpv::uses::kTransferDestination}});
            VkBufferImageCopy copy{.imageSubresource = {image.aspect, 0, 0, 1}, .imageExtent = {w, h, 1}};
            vkCmdCopyBufferToImage(rec.cmd(), staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        });
        lpv::destroyBuffer(*ctx_, staging);
        return image;
    }
    static lpv::Image uploadHalf4(const std::vector<glm::vec3>& values, float w4, uint32_t w, uint32_t h) {
        std::vector<uint16_t> halves;
        for (const glm::vec3& v : values)
            for (float f : {v.x, v.y, v.z, w4}) halves.push_back(glm::packHalf1x16(f));
        return upload(halves.data(), halves.size() * 2, VK_FORMAT_R16G16B16A16_SFLOAT, w, h);
    }
    static GpuBuffers uploadBuffers(const lpv::SsdoBuffers& b) {
        GpuBuffers g;
        g.depth = upload(b.depth.data(), b.depth.size() * 4, VK_FORMAT_D32_SFLOAT, b.width, b.height);
        g.normal = uploadHalf4(b.normal, 64.0f, b.width, b.height);
        g.light = uploadHalf4(b.light, 0.0f, b.width, b.height);
        g.albedo = uploadHalf4(b.albedo, 1.0f, b.width, b.height);
        return g;
    }
    static void destroyBuffers(GpuBuffers& g) {
        for (lpv::Image* image : {&g.depth, &g.normal, &g.light, &g.albedo}) lpv::destroyImage(*ctx_, *image);
    }
    // Reads an RGBA16F image a pass wrote.
    static Readback read(const lpv::Image& image) {
        record([&](const lpv::PassRecorder& rec) { rec.use({{&image, lpv::uses::kTransferSource}}); });
        std::vector<uint8_t> raw = lpv::readbackImage(*ctx_, image, 8);
        Readback r{image.extent.width, image.extent.height, {}};
        const uint16_t* halves = reinterpret_cast<const uint16_t*>(raw.data());
        for (size_t i = 0; i < size_t(r.width) * r.height; ++i)
            r.texels.emplace_back(glm::unpackHalf1x16(halves[4 * i]), glm::unpackHalf1x16(halves[4 * i + 1]),
                                  glm::unpackHalf1x16(halves[4 * i + 2]), glm::unpackHalf1x16(halves[4 * i + 3]));
        return r;
    }

    // Runs the SSDO pass alone at full resolution and compares every output with the reference.
    static void expectMatchesReference(const lpv::test::SyntheticScene& scene, uint32_t w, uint32_t h,
                                       const lpv::SsdoSettings& settings) {
        lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
        gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
        std::vector<lpv::SsdoPixel> reference = lpv::ssdoReference(buffers, view, settings);

        GpuBuffers gpuBuffers = uploadBuffers(buffers);
        lpv::SsdoTargets targets = lpv::createSsdoTargets(*ctx_, w, h, 1, false);
        lpv::SsdoPass::Bindings bindings = pass_.bind(*ctx_, gpuBuffers.sources(), targets.raw);
        record([&](const lpv::PassRecorder& rec) { pass_.record(rec, bindings, lpv::ssdoUniformsFor(view, settings)); });
        Readback gi = read(targets.raw[lpv::kSsdoGi]);
        Readback direct = read(targets.raw[lpv::kSsdoDirect]);
        Readback bounce = read(targets.raw[lpv::kSsdoBounce]);
        Readback cone = read(targets.raw[lpv::kSsdoBentCone]);

        auto close = [](float gpu, float cpu) { return std::abs(gpu - cpu) <= 2e-3f * std::max(1.0f, std::abs(cpu)); };
        size_t mismatched = 0;
        double visibilityError = 0.0;
        float largestBounce = 0.0f;
        for (size_t i = 0; i < reference.size(); ++i) {
            const lpv::SsdoPixel& r = reference[i];
            bool ok = close(gi.at(i).a, r.visibility) && close(cone.at(i).w, r.cosAperture);
            for (int c = 0; c < 3; ++c) {
                ok = ok && close(gi.at(i)[c], r.gi[c]) && close(direct.at(i)[c], r.direct[c]) &&
                     close(bounce.at(i)[c], r.bounce[c]) && close(cone.at(i)[c], r.bentNormal[c]);
            }
            mismatched += ok ? 0 : 1;
            visibilityError += std::abs(gi.at(i).a - r.visibility);
            largestBounce = std::max(largestBounce, r.bounce.x);
        }
        EXPECT_LE(mismatched, reference.size() / 100) << mismatched << " of " << reference.size() << " pixels differ";
        EXPECT_LT(visibilityError / reference.size(), 1e-3);
        if (settings.mode == SSDO_MODE_SSDO && buffers.light[0] != buffers.light.back()) {
            EXPECT_GT(largestBounce, 0.0f);  // the comparison covers a non-zero bounce
        }
        pass_.destroyBindings(*ctx_, bindings);
        lpv::destroySsdoTargets(*ctx_, targets);
        destroyBuffers(gpuBuffers);
    }

    static lpv::SsdoPass pass_;
};

lpv::SsdoPass SsdoGpu::pass_;

lpv::SsdoSettings settingsFor(uint32_t mode, bool bentCone, uint32_t samples = 16) {
    lpv::SsdoSettings s;
    s.mode = mode;
    s.bentCone = bentCone;
    s.sampleCount = samples;
    s.radius = 0.5f;
    s.ambient = skyAmbient();
    s.ambientIntensity = 0.8f;
    s.bounceStrength = 1.0f;
    return s;
}

double meanOf(const Readback& r, const lpv::SsdoBuffers& b, int channel, bool floorOnly) {
    double sum = 0.0;
    int n = 0;
    for (size_t i = 0; i < r.texels.size(); ++i) {
        if (b.depth[i] >= 1.0f || (floorOnly && b.normal[i].y < 0.5f)) continue;
        sum += r.at(i)[channel];
        ++n;
    }
    return n ? sum / n : 0.0;
}

}  // namespace

TEST_F(SsdoGpu, FlatPlaneMatchesReference) {
    EXPECT_TRUE(ctx_->validationEnabled());  // "validation clean" below means something
    const uint32_t w = 96, h = 54;
    for (uint32_t mode : {SSDO_MODE_AO, SSDO_MODE_SSDO, SSDO_MODE_HBAO})
        expectMatchesReference(lpv::test::flatPlaneScene(w, h), w, h, settingsFor(mode, false));
}

TEST_F(SsdoGpu, CornerMatchesReferenceInEveryMode) {
    const uint32_t w = 96, h = 54;
    expectMatchesReference(lpv::test::cornerScene(w, h), w, h, settingsFor(SSDO_MODE_AO, false, 8));
    expectMatchesReference(lpv::test::cornerScene(w, h), w, h, settingsFor(SSDO_MODE_SSDO, false, 16));
    expectMatchesReference(lpv::test::cornerScene(w, h), w, h, settingsFor(SSDO_MODE_SSDO, true, 32));
    lpv::SsdoSettings hbao = settingsFor(SSDO_MODE_HBAO, false);
    expectMatchesReference(lpv::test::cornerScene(w, h), w, h, hbao);
    hbao.hbaoDirections = 16;
    hbao.hbaoSteps = 24;
    hbao.hbaoAngleBiasDeg = 0.0f;
    expectMatchesReference(lpv::test::cornerScene(w, h), w, h, hbao);
}

TEST_F(SsdoGpu, BlurRemovesInterleavingWithoutCrossingTheCorner) {
    const uint32_t w = 96, h = 54;
    lpv::test::SyntheticScene scene = lpv::test::cornerScene(w, h);
    lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    GpuBuffers g = uploadBuffers(buffers);
    lpv::SsdoChain chain;
    chain.create(*ctx_, g.sources(), w, h, {.factor = 1, .blur = true, .termImages = true});
    record([&](const lpv::PassRecorder& rec) { chain.record(rec, view, settingsFor(SSDO_MODE_SSDO, false)); });
    Readback raw = read(chain.targets.raw[lpv::kSsdoGi]);
    Readback blurred = read(chain.targets.result(lpv::kSsdoGi));
    Readback blurredBounce = read(chain.targets.result(lpv::kSsdoBounce));
    // Far from the corner (V = 1 in every pattern) the raw SSDO ambient still varies with the
    // pattern (stratification error of cos theta); the blur averages the 16 patterns.
    auto spread = [&](const Readback& r) {
        double lo = 1e9, hi = -1e9;
        for (int y = 0; y < int(h); ++y)
            for (int x = 8; x < int(w) - 8; ++x) {
                size_t i = buffers.index(x, y);
                if (buffers.depth[i] >= 1.0f || buffers.normal[i].y < 0.5f || raw.at(i).a < 1.0f) continue;
                lpv::SsdoPixel probe = lpv::ssdoReferencePixel(buffers, view, settingsFor(SSDO_MODE_SSDO, false), x, y, 0);
                if (probe.visibility < 1.0f || y > int(h) - 4) continue;
                lo = std::min(lo, double(r.at(i).y));
                hi = std::max(hi, double(r.at(i).y));
            }
        return hi - lo;
    };
    double rawSpread = spread(raw), blurredSpread = spread(blurred);
    EXPECT_GT(rawSpread, 0.0);
    EXPECT_LT(blurredSpread, 0.5 * rawSpread) << "raw " << rawSpread << " blurred " << blurredSpread;
    // The red wall's bounce lands on the floor, the grey floor's on the wall; a blur that crossed
    // the corner would mix them: every floor pixel's blurred bounce stays red, every wall pixel's grey.
    int redFloor = 0;
    for (size_t i = 0; i < buffers.depth.size(); ++i) {
        if (buffers.depth[i] >= 1.0f) continue;
        glm::vec4 b = blurredBounce.at(i);
        if (buffers.normal[i].y > 0.5f && b.r > 1e-3f) {
            EXPECT_GT(b.r, 2.0f * b.g) << "floor pixel " << i;
            ++redFloor;
        }
        if (buffers.normal[i].x > 0.5f && b.r > 1e-3f) {
            EXPECT_NEAR(b.r, b.g, 0.02f * b.r) << "wall pixel " << i;
        }
    }
    EXPECT_GT(redFloor, 50);
    chain.destroy(*ctx_);
    destroyBuffers(g);
}

TEST_F(SsdoGpu, HalfAndQuarterResolutionFollowFullResolution) {
    const uint32_t w = 128, h = 72;
    lpv::test::SyntheticScene scene = lpv::test::cornerScene(w, h);
    lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    GpuBuffers g = uploadBuffers(buffers);
    std::vector<Readback> gi;
    for (uint32_t factor : {1u, 2u, 4u}) {
        lpv::SsdoChain chain;
        chain.create(*ctx_, g.sources(), w, h, {.factor = factor, .blur = true});
        lpv::GpuTimer timer(*ctx_);
        ctx_->submitAndWait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            chain.record(lpv::PassRecorder(cmd, *sync_, &timer), view, settingsFor(SSDO_MODE_SSDO, false));
        });
        timer.collect(false);
        std::vector<std::string> names;
        for (const auto& [name, ms] : timer.lastFrame()) names.push_back(name);
        std::vector<std::string> expected = factor > 1 ? std::vector<std::string>{"ssdo_downsample", "ssdo", "ssdo_blur", "ssdo_upsample", "frame"}
                                                       : std::vector<std::string>{"ssdo", "ssdo_blur", "frame"};
        EXPECT_EQ(names, expected);
        EXPECT_EQ(chain.targets.result(lpv::kSsdoGi).extent.width, w);
        gi.push_back(read(chain.targets.result(lpv::kSsdoGi)));
        chain.destroy(*ctx_);
    }
    // Visibility: the lower resolutions track the full-resolution result (mean abs difference),
    // and keep the contact shadow in the corner (mean floor visibility below 1, within 0.05).
    for (size_t k = 1; k < gi.size(); ++k) {
        double diff = 0.0;
        int n = 0;
        for (size_t i = 0; i < buffers.depth.size(); ++i) {
            if (buffers.depth[i] >= 1.0f) continue;
            diff += std::abs(gi[k].at(i).a - gi[0].at(i).a);
            ++n;
        }
        EXPECT_LT(diff / n, k == 1 ? 0.04 : 0.08) << "factor " << (1 << k);
        EXPECT_NEAR(meanOf(gi[k], buffers, 3, true), meanOf(gi[0], buffers, 3, true), 0.05) << "factor " << (1 << k);
        EXPECT_NEAR(meanOf(gi[k], buffers, 0, false), meanOf(gi[0], buffers, 0, false),
                    0.1 * meanOf(gi[0], buffers, 0, false));
    }
    EXPECT_LT(meanOf(gi[0], buffers, 3, true), 0.99);  // 0.967 measured: the corner's contact shadow
    destroyBuffers(g);
}

TEST_F(SsdoGpu, TemporalBlendsReprojectsAndRestartsAtDisocclusion) {
    const uint32_t w = 64, h = 36;
    const float blend = 0.25f;
    lpv::test::SyntheticScene scene = lpv::test::flatPlaneScene(w, h);
    lpv::SsdoBuffers first = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    // Input images that encode each pixel's world x: reprojection is right when the history it
    // fetches holds the same world x as the pixel itself.
    auto worldX = [&](const lpv::SsdoBuffers& b, const gpu::ViewUniforms& v) {
        std::vector<glm::vec3> values(b.depth.size(), glm::vec3(0.0f));
        for (int y = 0; y < int(h); ++y)
            for (int x = 0; x < int(w); ++x) {
                size_t i = b.index(x, y);
                if (b.depth[i] < 1.0f) values[i] = glm::vec3(lpv::reconstructWorldPosition(v, w, h, x, y, b.depth[i]).x, 1.0f, 2.0f);
            }
        return values;
    };
    GpuBuffers g1 = uploadBuffers(first);
    lpv::Image a = uploadHalf4(std::vector<glm::vec3>(first.depth.size(), glm::vec3(1.0f, 2.0f, 3.0f)), 1.0f, w, h);
    lpv::Image b = uploadHalf4(std::vector<glm::vec3>(first.depth.size(), glm::vec3(3.0f, 2.0f, -1.0f)), 0.0f, w, h);

    lpv::SsdoTemporalPass temporal;
    temporal.create(*ctx_, w, h, 1);
    // Frame 1 (no history): the output is the input. Frame 2, static camera: mix(a, b, blend).
    temporal.bind(*ctx_, g1.depth, g1.normal, {&a});
    record([&](const lpv::PassRecorder& rec) { temporal.record(rec, view, view, blend); });
    Readback out1 = read(temporal.result(0));
    temporal.bind(*ctx_, g1.depth, g1.normal, {&b});
    record([&](const lpv::PassRecorder& rec) { temporal.record(rec, view, view, blend); });
    Readback out2 = read(temporal.result(0));
    int foreground = 0;
    for (size_t i = 0; i < first.depth.size(); ++i) {
        EXPECT_EQ(out1.at(i), glm::vec4(1.0f, 2.0f, 3.0f, 1.0f));
        glm::vec4 expected = first.depth[i] < 1.0f ? glm::mix(glm::vec4(1, 2, 3, 1), glm::vec4(3, 2, -1, 0), blend)
                                                   : glm::vec4(3, 2, -1, 0);  // background: no history
        foreground += first.depth[i] < 1.0f;
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(out2.at(i)[c], expected[c], 2e-3f) << "pixel " << i;
    }
    EXPECT_GT(foreground, int(w * h / 2));

    // Frame 3: the floor jumps up by 0.3 m under a static camera: every history sample is another
    // surface, so the output restarts from the input (a).
    lpv::test::SyntheticScene raised = scene;
    raised.planes[0].offset = 0.3f;
    lpv::SsdoBuffers moved = lpv::test::rayCast(raised, w, h);
    GpuBuffers g2 = uploadBuffers(moved);
    temporal.bind(*ctx_, g2.depth, g2.normal, {&a});
    record([&](const lpv::PassRecorder& rec) { temporal.record(rec, view, view, blend); });
    Readback out3 = read(temporal.result(0));
    for (size_t i = 0; i < moved.depth.size(); ++i) EXPECT_EQ(out3.at(i), glm::vec4(1.0f, 2.0f, 3.0f, 1.0f)) << i;

    // Frames 4-5: the camera moves sideways by 0.2 m; the inputs hold world x. With reprojection
    // the history holds the same world x up to one pixel footprint (about 0.05 m here), without it
    // the error would be the camera's whole shift.
    temporal.reset();
    lpv::test::SyntheticScene shifted = scene;
    shifted.camera = lpv::test::lookAtCamera({0.5f, 2.0f, 3.0f}, {0.2f, 0, 0}, w, h);
    gpu::ViewUniforms view2 = lpv::viewUniformsFor(shifted.camera, w, h);
    lpv::SsdoBuffers second = lpv::test::rayCast(shifted, w, h);
    GpuBuffers g3 = uploadBuffers(second);
    lpv::Image x1 = uploadHalf4(worldX(first, view), 1.0f, w, h);
    lpv::Image x2 = uploadHalf4(worldX(second, view2), 1.0f, w, h);
    temporal.bind(*ctx_, g1.depth, g1.normal, {&x1});
    record([&](const lpv::PassRecorder& rec) { temporal.record(rec, view, view, blend); });
    temporal.bind(*ctx_, g3.depth, g3.normal, {&x2});
    record([&](const lpv::PassRecorder& rec) { temporal.record(rec, view2, view, blend); });
    Readback out5 = read(temporal.result(0));
    std::vector<glm::vec3> truth = worldX(second, view2), unreprojected = worldX(first, view);
    double error = 0.0, naive = 0.0;
    int n = 0;
    for (size_t i = 0; i < second.depth.size(); ++i) {
        if (second.depth[i] >= 1.0f || first.depth[i] >= 1.0f) continue;
        error += std::abs(out5.at(i).x - truth[i].x);
        naive += std::abs((1.0f - blend) * unreprojected[i].x + blend * truth[i].x - truth[i].x);
        ++n;
    }
    error /= n;
    naive /= n;
    EXPECT_LT(error, 0.03) << "naive " << naive;
    EXPECT_GT(naive, 0.1);

    temporal.destroy(*ctx_);
    for (lpv::Image* image : {&a, &b, &x1, &x2}) lpv::destroyImage(*ctx_, *image);
    destroyBuffers(g1);
    destroyBuffers(g2);
    destroyBuffers(g3);
}

