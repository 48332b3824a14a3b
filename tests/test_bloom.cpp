// Bloom (src/passes/bloom_pass, shaders/bloom_*.comp.glsl) against a CPU reference of the same
// chain written here: bright pass, 2x2 means down, bilinear (clamp to edge) additions up. Plus the
// oracles of its design: the chain keeps the bright pass's mean, it changes only the display
// image, and without light above the threshold (or at intensity 0) the display is unchanged.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "color/color.h"
#include "config/config.h"
#include "render_test_util.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {
namespace {

struct Plane {
    int width = 0, height = 0;
    std::vector<glm::vec3> texels;
    glm::vec3 at(int x, int y) const {
        return texels[size_t(std::clamp(y, 0, height - 1)) * size_t(width) + size_t(std::clamp(x, 0, width - 1))];
    }
};

Plane brightPass(const HostImage& hdr, float exposureScale, float threshold) {
    Plane out{int(hdr.width), int(hdr.height), {}};
    for (size_t p = 0; p < size_t(hdr.width) * hdr.height; ++p) {
        const glm::vec3 c(hdr.pixels[3 * p], hdr.pixels[3 * p + 1], hdr.pixels[3 * p + 2]);
        const double y = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        const double scaled = y * exposureScale;
        out.texels.push_back(scaled > threshold ? c * float((scaled - threshold) / scaled) : glm::vec3(0.0f));
    }
    return out;
}

Plane downsample(const Plane& source) {
    Plane out{std::max(1, (source.width + 1) / 2), std::max(1, (source.height + 1) / 2), {}};
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            out.texels.push_back(0.25f * (source.at(2 * x, 2 * y) + source.at(2 * x + 1, 2 * y) + source.at(2 * x, 2 * y + 1) +
                                          source.at(2 * x + 1, 2 * y + 1)));
    return out;
}

// Bilinear filtering of `source` at normalised coordinates, texel centres at (i + 0.5) / size.
glm::vec3 bilinear(const Plane& source, double u, double v) {
    const double x = u * source.width - 0.5, y = v * source.height - 0.5;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float fx = float(x - x0), fy = float(y - y0);
    return (1 - fy) * ((1 - fx) * source.at(x0, y0) + fx * source.at(x0 + 1, y0)) +
           fy * ((1 - fx) * source.at(x0, y0 + 1) + fx * source.at(x0 + 1, y0 + 1));
}

// The chain's first level after the way up: the sum of every level.
Plane referenceBloom(const HostImage& hdr, float exposureScale, float threshold, int levelCount) {
    std::vector<Plane> levels;
    levels.push_back(downsample(brightPass(hdr, exposureScale, threshold)));
    while (int(levels.size()) < levelCount) levels.push_back(downsample(levels.back()));
    for (int i = levelCount - 2; i >= 0; --i) {
        Plane& target = levels[size_t(i)];
        for (int y = 0; y < target.height; ++y)
            for (int x = 0; x < target.width; ++x)
                target.texels[size_t(y) * size_t(target.width) + size_t(x)] +=
                    bilinear(levels[size_t(i) + 1], (x + 0.5) / target.width, (y + 0.5) / target.height);
    }
    return levels.front();
}

glm::dvec3 mean(const std::vector<glm::vec3>& texels) {
    glm::dvec3 sum(0.0);
    for (const glm::vec3& t : texels) sum += glm::dvec3(t);
    return sum / double(texels.size());
}

class Bloom : public GpuSuite {
protected:
    struct Frame {
        HostImage hdr, display, bloom;
        gpu::LuminanceStats stats{};
    };
    Frame render(const std::vector<std::string>& overrides) {
        const auto box = makeCornellBoxRenderer(*ctx_, 96, 72, overrides);
        Renderer& renderer = *box->renderer;
        const Config& config = box->config;
        renderer.renderFrame(true);
        Frame frame{renderer.readback("hdr"), renderer.readback("display"), {}, renderer.luminanceStats()};
        if (config.bloom) {
            frame.bloom = renderer.readback("bloom");
            // Its own GPU timer, as every pass.
            const auto& timed = renderer.timer().lastFrame();
            EXPECT_TRUE(std::any_of(timed.begin(), timed.end(), [](const auto& pass) { return pass.first == "bloom"; }));
        }
        return frame;
    }
};

TEST_F(Bloom, ChainMatchesTheCpuReferenceAndKeepsTheBrightPassMean) {
    for (int levels : {1, 4, 6}) {
        SCOPED_TRACE("levels " + std::to_string(levels));
        const Frame frame = render({"post.bloom=true", "post.bloom_threshold=0.5", "post.bloom_levels=" + std::to_string(levels)});
        const Plane expected = referenceBloom(frame.hdr, frame.stats.exposureScale, 0.5f, levels);
        ASSERT_EQ(int(frame.bloom.width), expected.width);
        ASSERT_EQ(int(frame.bloom.height), expected.height);
        double largest = 0.0, worst = 0.0;
        for (const glm::vec3& t : expected.texels) largest = std::max(largest, double(std::max({t.r, t.g, t.b})));
        ASSERT_GT(largest, 0.01);  // the spot's floor blooms
        for (size_t i = 0; i < expected.texels.size(); ++i)
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::fabs(double(frame.bloom.pixels[3 * i + size_t(c)]) - expected.texels[i][c]));
        // Half floats at every level and the sampler's fixed-point bilinear weights.
        EXPECT_LE(worst, 0.01 * largest) << "largest difference " << worst << " of " << largest;

        // Mean of each level = mean of the bright pass: exact while every level halves an even
        // size (2x2 means down; bilinear with clamp to edge up gives each coarse texel a total
        // weight of 4), a few per cent off once a level repeats an odd size's last row. So the
        // bloom the tone map adds (sum / levels) has the bright pass's mean: it moves light, it
        // does not make it.
        bool evenChain = true;
        for (int i = 0, w = 96, h = 72; i < levels; ++i, w = (w + 1) / 2, h = (h + 1) / 2) evenChain = evenChain && w % 2 == 0 && h % 2 == 0;
        const double tolerance = evenChain ? 0.005 : 0.08;
        const glm::dvec3 bright = mean(brightPass(frame.hdr, frame.stats.exposureScale, 0.5f).texels);
        std::vector<glm::vec3> gpuBloom;
        for (size_t i = 0; i < expected.texels.size(); ++i)
            gpuBloom.emplace_back(frame.bloom.pixels[3 * i], frame.bloom.pixels[3 * i + 1], frame.bloom.pixels[3 * i + 2]);
        const glm::dvec3 added = mean(gpuBloom) / double(levels);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(added[c], bright[c], tolerance * bright[c]) << "channel " << c << " even " << evenChain;
    }
}

TEST_F(Bloom, ChangesOnlyTheDisplayAndNothingBelowTheThreshold) {
    const Frame plain = render({});
    const Frame bloomed = render({"post.bloom=true", "post.bloom_threshold=0.5", "post.bloom_intensity=1"});
    EXPECT_EQ(plain.hdr.pixels, bloomed.hdr.pixels);  // frame.exr, the AOVs and the metrics are before it
    double plainSum = 0.0, bloomedSum = 0.0;
    for (size_t i = 0; i < plain.display.pixels.size(); ++i) {
        plainSum += plain.display.pixels[i];
        bloomedSum += bloomed.display.pixels[i];
    }
    EXPECT_GT(bloomedSum, 1.01 * plainSum);
    // Intensity 0, or a threshold above every pixel: the display is the one without bloom.
    EXPECT_EQ(render({"post.bloom=true", "post.bloom_intensity=0"}).display.pixels, plain.display.pixels);
    EXPECT_EQ(render({"post.bloom=true", "post.bloom_threshold=1000", "post.bloom_intensity=5"}).display.pixels,
              plain.display.pixels);
}

}  // namespace
}  // namespace lpv::test
