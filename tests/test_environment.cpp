// SH ambient light from a lat-long EXR file (io/image_io.h readLatLongExr, lpv/sh_environment.h
// loadEnvironmentSh): clear errors for bad files, and the projection through the file path
// against the closed forms (constant map: E = pi L; one bright texel: the clamped-cosine lobe
// within the 9-coefficient truncation error, 3/32 of the lobe's peak).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "io/image_io.h"
#include "lpv/sh_environment.h"
#include "sh.h"
#include "test_support.h"

using lpv::test::errorOf;

namespace {

constexpr double kPi = std::numbers::pi;

class EnvironmentFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("lpv_environment_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string pathOf(const std::string& name) const { return (dir / name).string(); }
    std::string writeMap(const std::string& name, uint32_t width, uint32_t height, const std::vector<float>& rgb) const {
        std::string path = pathOf(name);
        lpv::writeExr(path, width, height, rgb.data(), 3);
        return path;
    }
    std::filesystem::path dir;
};

glm::vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> gauss;
    return glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_F(EnvironmentFile, MissingFileIsAnInputErrorNamingIt) {
    std::string path = pathOf("no_such_sky.exr");
    std::string message = errorOf([&] { lpv::loadEnvironmentSh(path); });
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(contains(message, "cannot open")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST_F(EnvironmentFile, MalformedFileIsAnInputErrorNamingIt) {
    std::string path = pathOf("garbage.exr");
    std::ofstream(path, std::ios::binary) << "not an OpenEXR file\x01\x02";
    std::string message = errorOf([&] { lpv::loadEnvironmentSh(path); });
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(contains(message, "cannot read EXR")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    // A truncated real file is malformed too.
    std::string good = writeMap("good.exr", 16, 8, std::vector<float>(16 * 8 * 3, 1.0f));
    std::string truncated = pathOf("truncated.exr");
    std::filesystem::copy_file(good, truncated);
    std::filesystem::resize_file(truncated, std::filesystem::file_size(good) / 2);
    message = errorOf([&] { lpv::loadEnvironmentSh(truncated); });
    EXPECT_TRUE(contains(message, truncated)) << message;
}

TEST_F(EnvironmentFile, MapsThatAreNotTwoToOneAreRefused) {
    for (auto [w, h] : {std::pair<uint32_t, uint32_t>{16, 16}, {15, 8}, {8, 16}}) {
        std::string path = writeMap("square.exr", w, h, std::vector<float>(w * h * 3, 1.0f));
        std::string message = errorOf([&] { lpv::loadEnvironmentSh(path); });
        EXPECT_TRUE(contains(message, path)) << message;
        EXPECT_TRUE(contains(message, std::to_string(w) + "x" + std::to_string(h))) << message;
        EXPECT_TRUE(contains(message, "twice as wide")) << message;
    }
}

TEST_F(EnvironmentFile, NonFiniteTexelIsRefused) {
    std::vector<float> rgb(16 * 8 * 3, 1.0f);
    rgb[5 * 3 + 1] = std::numeric_limits<float>::infinity();
    std::string path = writeMap("inf.exr", 16, 8, rgb);
    std::string message = errorOf([&] { lpv::loadEnvironmentSh(path); });
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(contains(message, "not finite")) << message;
}

TEST_F(EnvironmentFile, ConstantMapGivesPiTimesRadianceAtEveryNormal) {
    const glm::vec3 radiance(0.25f, 0.5f, 1.5f);
    const uint32_t width = 256, height = 128;
    std::vector<float> rgb;
    for (uint32_t i = 0; i < width * height; ++i) rgb.insert(rgb.end(), {radiance.x, radiance.y, radiance.z});
    gpu::SH9Color sh = lpv::loadEnvironmentSh(writeMap("constant.exr", width, height, rgb));
    std::mt19937 rng(23);
    for (int trial = 0; trial < 50; ++trial) {
        glm::vec3 n = randomUnit(rng);
        glm::vec3 e = lpv::environmentIrradiance(sh, n);
        // Band 2 carries the O(1/H^2) row-midpoint error of the projection (about 1e-4 here).
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], kPi * radiance[k], 2e-4 * kPi * radiance[k]);
    }
}

TEST_F(EnvironmentFile, SingleDirectionMatchesClampedCosineWithinNineCoefficientError) {
    // A single bright texel is a small source of power L * Omega; its exact irradiance is
    // L Omega max(0, n.l). Nine coefficients reproduce the clamped cosine up to the truncation
    // error 3/32 (the largest |1/4 + t/2 + (5/32)(3t^2 - 1) - max(0, t)|, at t = 0).
    const uint32_t width = 64, height = 32, tx = 10, ty = 9;
    const float value = 500.0f;
    std::vector<float> rgb(width * height * 3, 0.0f);
    for (int k = 0; k < 3; ++k) rgb[(ty * width + tx) * 3 + k] = value;
    gpu::SH9Color sh = lpv::loadEnvironmentSh(writeMap("one_texel.exr", width, height, rgb));
    glm::vec3 light = lpv::directionFromLatLong({(tx + 0.5f) / width, (ty + 0.5f) / height});
    double power = value * lpv::latLongTexelSolidAngle(ty, width, height);
    std::mt19937 rng(29);
    for (int trial = 0; trial < 200; ++trial) {
        glm::vec3 n = randomUnit(rng);
        double t = glm::dot(n, light);
        double exact = power * std::max(0.0, t);
        double e = lpv::environmentIrradiance(sh, n).y;
        EXPECT_LE(std::abs(e - exact), (3.0 / 32.0 + 1e-4) * power) << "n.l = " << t;
    }
    // The lobe is centred on the texel: the largest irradiance is found facing it.
    EXPECT_GT(lpv::environmentIrradiance(sh, light).x, 0.99 * power * (1.0 - 3.0 / 32.0));
}

TEST(Environment, ShippedSkyLoadsAndIsBrighterFromAbove) {
    const std::string path = std::string(LPV_SCENES_DIR) + "/environments/sky.exr";
    lpv::FloatRgbImage image = lpv::readLatLongExr(path);
    EXPECT_EQ(image.width, 128u);
    EXPECT_EQ(image.height, 64u);
    gpu::SH9Color sh = lpv::loadEnvironmentSh(path);
    glm::vec3 up = lpv::environmentIrradiance(sh, {0, 1, 0});
    glm::vec3 down = lpv::environmentIrradiance(sh, {0, -1, 0});
    for (int k = 0; k < 3; ++k) {
        EXPECT_GT(up[k], 3.0f * down[k]);
        EXPECT_GT(down[k], 0.0f);
    }
    EXPECT_GT(up.z, up.x * 0.5f);  // a blue sky, not a black one
}
