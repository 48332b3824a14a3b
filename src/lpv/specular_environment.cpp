#include "lpv/specular_environment.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>

#include "lpv/sh_environment.h"

namespace lpv {

namespace {

constexpr double kPi = std::numbers::pi;

// One level of an image pyramid: linear RGB, row 0 at the top.
struct Level {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> texels;
};

// Bilinear read at (u, v) in [0, 1]^2 with texel centres at (i + 0.5) / size: u wraps around the
// azimuth, v clamps at the poles (the sampler the GPU reads the chain with).
glm::vec3 bilinear(const glm::vec3* texels, uint32_t width, uint32_t height, glm::vec2 uv) {
    double x = double(uv.x) * width - 0.5, y = double(uv.y) * height - 0.5;
    double x0 = std::floor(x), y0 = std::floor(y);
    float fx = float(x - x0), fy = float(y - y0);
    auto column = [&](double c) { return uint32_t(((int64_t(c) % width) + width) % width); };
    auto row = [&](double r) { return uint32_t(std::clamp<int64_t>(int64_t(r), 0, int64_t(height) - 1)); };
    uint32_t xa = column(x0), xb = column(x0 + 1.0), ya = row(y0), yb = row(y0 + 1.0);
    glm::vec3 top = glm::mix(texels[ya * width + xa], texels[ya * width + xb], fx);
    glm::vec3 bottom = glm::mix(texels[yb * width + xa], texels[yb * width + xb], fx);
    return glm::mix(top, bottom, fy);
}

glm::vec3 sampleLevelData(const Level& level, glm::vec2 uv) {
    return bilinear(level.texels.data(), level.width, level.height, uv);
}

// Level 0: the source resampled to width x width / 2 by averaging s x s bilinear reads per texel
// (s = 1, an exact copy, when the sizes match).
Level resampleBase(const FloatRgbImage& map, uint32_t width) {
    Level base{width, width / 2, {}};
    base.texels.resize(size_t(base.width) * base.height);
    const auto* source = reinterpret_cast<const glm::vec3*>(map.rgb.data());
    uint32_t s = std::max(1u, (map.width + width - 1) / width);
    for (uint32_t y = 0; y < base.height; ++y)
        for (uint32_t x = 0; x < base.width; ++x) {
            glm::vec3 sum(0.0f);
            for (uint32_t j = 0; j < s; ++j)
                for (uint32_t i = 0; i < s; ++i) {
                    glm::vec2 uv((float(x) + (float(i) + 0.5f) / float(s)) / float(base.width),
                                 (float(y) + (float(j) + 0.5f) / float(s)) / float(base.height));
                    sum += bilinear(source, map.width, map.height, uv);
                }
            base.texels[size_t(y) * base.width + x] = sum / float(s * s);
        }
    return base;
}

// 2x2 box-filtered pyramid of level 0 down to one row (the source of the filtered reads). Each
// texel is the mean over its patch of sphere: the two rows it merges weigh by their solid angle
// (near the poles a lat-long row covers far less of the sphere than the row beside it).
std::vector<Level> boxPyramid(Level base) {
    std::vector<Level> pyramid{std::move(base)};
    while (pyramid.back().height > 1) {
        const Level& above = pyramid.back();
        Level next{above.width / 2, above.height / 2, {}};
        next.texels.resize(size_t(next.width) * next.height);
        for (uint32_t y = 0; y < next.height; ++y) {
            auto top = float(latLongTexelSolidAngle(2 * y, above.width, above.height));
            auto bottom = float(latLongTexelSolidAngle(2 * y + 1, above.width, above.height));
            float topWeight = top / (top + bottom);
            for (uint32_t x = 0; x < next.width; ++x) {
                auto at = [&](uint32_t dx, uint32_t dy) { return above.texels[size_t(2 * y + dy) * above.width + 2 * x + dx]; };
                next.texels[size_t(y) * next.width + x] =
                    0.5f * (topWeight * (at(0, 0) + at(1, 0)) + (1.0f - topWeight) * (at(0, 1) + at(1, 1)));
            }
        }
        pyramid.push_back(std::move(next));
    }
    return pyramid;
}

glm::vec3 samplePyramid(const std::vector<Level>& pyramid, glm::vec2 uv, double lod) {
    lod = std::clamp(lod, 0.0, double(pyramid.size() - 1));
    auto lower = size_t(std::floor(lod));
    size_t upper = std::min(lower + 1, pyramid.size() - 1);
    return glm::mix(sampleLevelData(pyramid[lower], uv), sampleLevelData(pyramid[upper], uv), float(lod - double(lower)));
}

// Van der Corput's radical inverse in base 2: the bits of i mirrored behind the binary point.
double radicalInverse(uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return double(bits) * 0x1p-32;
}

// Point i of an n-point Hammersley set in [0, 1)^2.
glm::dvec2 hammersley(uint32_t i, uint32_t n) { return {(double(i) + 0.5) / double(n), radicalInverse(i)}; }

// GGX half-vector around +Z for a uniform point: cos(theta_h) by inverting the NDF's CDF.
glm::dvec3 ggxHalfVector(glm::dvec2 xi, double alpha) {
    double a2 = alpha * alpha;
    double cosTheta = std::sqrt((1.0 - xi.x) / (1.0 + (a2 - 1.0) * xi.x));
    double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    double phi = 2.0 * kPi * xi.y;
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

double ggxDistribution(double cosHalf, double alpha) {
    double a2 = alpha * alpha;
    double d = cosHalf * cosHalf * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Smith masking of one direction for GGX (the exact separable form).
double smithG1(double cosTheta, double alpha) {
    double a2 = alpha * alpha;
    return 2.0 * cosTheta / (cosTheta + std::sqrt(a2 + (1.0 - a2) * cosTheta * cosTheta));
}

// An orthonormal basis with `n` as its third axis (Duff et al. 2017).
void basisAround(glm::dvec3 n, glm::dvec3& t, glm::dvec3& b) {
    double sign = std::copysign(1.0, n.z);
    double a = -1.0 / (sign + n.z);
    double c = n.x * n.y * a;
    t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

// One sample of a rough level's lobe in the frame of its texel's direction (n = v = r = +Z): the
// same for every texel, so computed once per level.
struct LobeSample {
    glm::dvec3 light;  // the reflected direction, local
    double weight;     // n.l
    double lod;        // the pyramid level whose texels match the sample's solid angle
};

std::vector<LobeSample> lobeSamples(double alpha, uint32_t samples, const Level& base) {
    // pdf(l) = D (n.h) / (4 v.h) = D / 4 with n = v; each sample stands for 1 / (N pdf) sr.
    const double texelSolidAngle = 4.0 * kPi / (double(base.width) * base.height);
    std::vector<LobeSample> lobe;
    for (uint32_t i = 0; i < samples; ++i) {
        glm::dvec3 h = ggxHalfVector(hammersley(i, samples), alpha);
        double cosLight = 2.0 * h.z * h.z - 1.0;
        if (cosLight <= 0.0) continue;
        double sampleSolidAngle = 4.0 / (double(samples) * ggxDistribution(h.z, alpha));
        lobe.push_back({2.0 * h.z * h - glm::dvec3(0.0, 0.0, 1.0), cosLight,
                        std::max(0.0, 0.5 * std::log2(sampleSolidAngle / texelSolidAngle))});
    }
    return lobe;
}

// One texel of a rough level: the n.l-weighted GGX convolution around `r`.
glm::vec3 convolve(const std::vector<Level>& pyramid, glm::dvec3 r, const std::vector<LobeSample>& lobe) {
    glm::dvec3 t, b;
    basisAround(r, t, b);
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (const LobeSample& s : lobe) {
        glm::dvec3 l = t * s.light.x + b * s.light.y + r * s.light.z;
        sum += s.weight * glm::dvec3(samplePyramid(pyramid, latLongFromDirection(glm::vec3(l)), s.lod));
        weight += s.weight;
    }
    return glm::vec3(sum / weight);
}

// Runs rows(first, end) over [0, count) split across the machine's cores.
void forRows(uint32_t count, const std::function<void(uint32_t, uint32_t)>& rows) {
    uint32_t threads = std::clamp(std::thread::hardware_concurrency(), 1u, std::max(1u, count));
    std::vector<std::thread> workers;
    for (uint32_t k = 0; k < threads; ++k)
        workers.emplace_back(rows, count * k / threads, count * (k + 1) / threads);
    for (std::thread& worker : workers) worker.join();
}

}  // namespace

PrefilteredEnvironment prefilterEnvironment(const FloatRgbImage& map, const PrefilterSettings& settings) {
    uint32_t width = std::clamp(std::bit_floor(std::max(map.width, 1u)), settings.minBaseWidth, settings.maxBaseWidth);
    std::vector<Level> pyramid = boxPyramid(resampleBase(map, width));
    const Level& base = pyramid.front();
    PrefilteredEnvironment env{base.width, base.height, {base.texels}};
    for (uint32_t k = 1; k < settings.levels; ++k) {
        uint32_t w = std::max(1u, base.width >> k), h = std::max(1u, base.height >> k);
        double roughness = double(k) / double(settings.levels - 1);
        // Each level has a quarter of the texels above it: twice the samples keep the filtered
        // reads on finer levels (less blur than the lobe) for half the time.
        const std::vector<LobeSample> lobe = lobeSamples(roughness * roughness, settings.samples << std::min(k - 1, 4u), base);
        std::vector<glm::vec3> level(size_t(w) * h);
        forRows(h, [&](uint32_t first, uint32_t end) {
            for (uint32_t y = first; y < end; ++y)
                for (uint32_t x = 0; x < w; ++x) {
                    glm::vec3 r = directionFromLatLong({(float(x) + 0.5f) / float(w), (float(y) + 0.5f) / float(h)});
                    level[size_t(y) * w + x] = convolve(pyramid, glm::dvec3(r), lobe);
                }
        });
        env.levels.push_back(std::move(level));
    }
    return env;
}

glm::vec3 sampleLevel(const PrefilteredEnvironment& env, uint32_t level, glm::vec3 direction) {
    uint32_t w = std::max(1u, env.width >> level), h = std::max(1u, env.height >> level);
    return bilinear(env.levels.at(level).data(), w, h, latLongFromDirection(direction));
}

glm::vec3 samplePrefiltered(const PrefilteredEnvironment& env, glm::vec3 direction, float roughness) {
    float lod = std::clamp(roughness, 0.0f, 1.0f) * float(env.levels.size() - 1);
    auto lower = uint32_t(std::floor(lod));
    uint32_t upper = std::min<uint32_t>(lower + 1, uint32_t(env.levels.size() - 1));
    return glm::mix(sampleLevel(env, lower, direction), sampleLevel(env, upper, direction), lod - float(lower));
}

float ggxSpecularAlbedo(float cosView, float roughness, uint32_t samples) {
    double nv = std::clamp(double(cosView), 1e-4, 1.0);
    double alpha = double(roughness) * double(roughness);
    glm::dvec3 v(std::sqrt(1.0 - nv * nv), 0.0, nv);
    double sum = 0.0;
    for (uint32_t i = 0; i < samples; ++i) {
        glm::dvec3 h = ggxHalfVector(hammersley(i, samples), alpha);
        double vh = glm::dot(v, h);
        glm::dvec3 l = 2.0 * vh * h - v;
        if (l.z <= 0.0 || vh <= 0.0) continue;
        // f (n.l) / pdf with pdf(l) = D (n.h) / (4 v.h) and f = D G / (4 (n.l)(n.v)).
        sum += smithG1(l.z, alpha) * smithG1(nv, alpha) * vh / (h.z * nv);
    }
    return float(sum / double(samples));
}

std::vector<float> specularAlbedoTable(uint32_t size) {
    std::vector<float> table(size_t(size) * size);
    for (uint32_t j = 0; j < size; ++j)
        for (uint32_t i = 0; i < size; ++i)
            table[size_t(j) * size + i] = ggxSpecularAlbedo((float(i) + 0.5f) / float(size), float(j) / float(size - 1));
    return table;
}

float specularAlbedoLookup(const std::vector<float>& table, uint32_t size, float cosView, float roughness) {
    double x = std::clamp(double(cosView) * size - 0.5, 0.0, double(size - 1));
    double y = std::clamp(double(roughness), 0.0, 1.0) * double(size - 1);
    auto x0 = uint32_t(x), y0 = uint32_t(y);
    uint32_t x1 = std::min(x0 + 1, size - 1), y1 = std::min(y0 + 1, size - 1);
    auto fx = float(x - x0), fy = float(y - y0);
    auto at = [&](uint32_t i, uint32_t j) { return table[size_t(j) * size + i]; };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

}  // namespace lpv
