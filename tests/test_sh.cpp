// Spherical harmonics (shaders/shared/sh.h) and environment projection (src/lpv/sh_environment.h),
// checked against numerical integration and the closed forms of Ramamoorthi and Hanrahan 2001.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "core/input_error.h"
#include "lpv/sh_environment.h"
#include "sh.h"
#include "test_support.h"

namespace {

using lpv::test::integrateSphere;

constexpr double kPi = std::numbers::pi;


// 1-D integral of g(t) over t in [a, b] times 2 pi: a zonal function over its polar cap.
double integrateZonal(const std::function<double(double)>& g, double a, double b, int steps = 20000) {
    double h = (b - a) / steps;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        sum += g(a + (i + 0.5) * h);
    }
    return 2.0 * kPi * sum * h;
}

// Zonal basis functions Y_l0(t), written from their definitions, independent of sh.h.
double zonalY(int l, double t) {
    if (l == 0) return std::sqrt(1.0 / (4.0 * kPi));
    if (l == 1) return std::sqrt(3.0 / (4.0 * kPi)) * t;
    return std::sqrt(5.0 / (16.0 * kPi)) * (3.0 * t * t - 1.0);
}

// The clamped cosine truncated to 2 or 3 bands, as a function of t = n.w (addition theorem:
// sum_l z_l sqrt((2l+1)/(4 pi)) P_l(t) = 1/4 + t/2 + (5/16) P2(t)).
double truncatedCosine(int bands, double t) {
    double value = 0.25 + 0.5 * t;
    if (bands == 3) value += 5.0 / 16.0 * 0.5 * (3.0 * t * t - 1.0);
    return value;
}

// Largest |truncatedCosine - max(0, t)| over t in [-1, 1], by scanning.
double truncationError(int bands) {
    double worst = 0.0;
    for (int i = 0; i <= 200000; ++i) {
        double t = -1.0 + i * 1e-5;
        worst = std::max(worst, std::abs(truncatedCosine(bands, t) - std::max(0.0, t)));
    }
    return worst;
}

glm::vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> gauss;
    return glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
}

gpu::SH9 randomSh9(std::mt19937& rng) {
    std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
    gpu::SH9 sh;
    for (float& c : sh.c) c = uniform(rng);
    return sh;
}

}  // namespace

TEST(Sh, BasisMatchesTabulatedFormulas) {
    const glm::vec3 directions[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f))};
    for (glm::vec3 w : directions) {
        float x = w.x, y = w.y, z = w.z;
        const float expected[9] = {0.282095f,         0.488603f * y,          0.488603f * z,
                                   0.488603f * x,     1.092548f * x * y,      1.092548f * y * z,
                                   0.315392f * (3 * z * z - 1), 1.092548f * x * z, 0.546274f * (x * x - y * y)};
        gpu::SH9 basis = gpu::shBasis3(w);
        glm::vec4 basis2 = gpu::shBasis2(w);
        for (int i = 0; i < 9; ++i) EXPECT_NEAR(basis.c[i], expected[i], 2e-6) << "index " << i;
        for (int i = 0; i < 4; ++i) EXPECT_EQ(basis2[i], basis.c[i]);
    }
}

TEST(Sh, BasisIsOrthonormal) {
    for (int a = 0; a < 9; ++a) {
        for (int b = a; b < 9; ++b) {
            double gram = integrateSphere([&](glm::vec3 w) {
                gpu::SH9 y = gpu::shBasis3(w);
                return double(y.c[a]) * double(y.c[b]);
            });
            EXPECT_NEAR(gram, a == b ? 1.0 : 0.0, 1e-5) << a << "," << b;
        }
    }
}

TEST(Sh, ClampedCosineZonalCoefficientsMatchIntegration) {
    const double published[3] = {0.886227, 1.023327, 0.495416};
    const float code[3] = {gpu::SH_COSINE_Z0, gpu::SH_COSINE_Z1, gpu::SH_COSINE_Z2};
    for (int l = 0; l < 3; ++l) {
        double integral = integrateZonal([&](double t) { return t * zonalY(l, t); }, 0.0, 1.0);
        EXPECT_NEAR(integral, published[l], 1e-6) << "band " << l;
        EXPECT_NEAR(code[l], integral, 1e-6) << "band " << l;
    }
}

TEST(Sh, TiltedClampedCosineProjectionMatchesIntegration) {
    // Projects max(0, n.w) onto the 9 basis functions numerically: checks the rotation formula,
    // including the signs of every band-2 function.
    glm::vec3 n = glm::normalize(glm::vec3(0.4f, -0.7f, 0.3f));
    gpu::SH9 code3 = gpu::shClampedCosine3(n);
    glm::vec4 code2 = gpu::shClampedCosine2(n);
    for (int i = 0; i < 9; ++i) {
        double projected = integrateSphere(
            [&](glm::vec3 w) { return std::max(0.0, double(glm::dot(n, w))) * gpu::shBasis3(w).c[i]; }, 2000, 800);
        EXPECT_NEAR(code3.c[i], projected, 2e-4) << "index " << i;
        if (i < 4) {
            EXPECT_FLOAT_EQ(code2[i], code3.c[i]);
        }
    }
}

TEST(Sh, RotatedLobeEvaluatesWithinTruncationError) {
    double error2 = truncationError(2);
    double error3 = truncationError(3);
    EXPECT_NEAR(error2, 0.25, 1e-6);     // at t = -1, 0 and 1
    EXPECT_NEAR(error3, 3.0 / 32.0, 1e-6);  // at t = 0
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        glm::vec3 n = randomUnit(rng);
        glm::vec3 w = randomUnit(rng);
        double t = glm::dot(n, w);
        float value2 = gpu::shEvaluate2(gpu::shClampedCosine2(n), w);
        float value3 = gpu::shEvaluate3(gpu::shClampedCosine3(n), w);
        EXPECT_NEAR(value2, truncatedCosine(2, t), 2e-6);
        EXPECT_NEAR(value3, truncatedCosine(3, t), 2e-6);
        EXPECT_LE(std::abs(value2 - std::max(0.0, t)), error2 + 2e-6);
        EXPECT_LE(std::abs(value3 - std::max(0.0, t)), error3 + 2e-6);
    }
}

TEST(Sh, ConeZonalCoefficientsMatchIntegration) {
    for (double degrees : {5.0, 20.0, 45.0, 60.0, 80.0, 90.0}) {
        double c = std::cos(degrees * kPi / 180.0);
        glm::vec3 zonal = gpu::shConeCosineZonal(float(c));
        for (int l = 0; l < 3; ++l) {
            double integral = integrateZonal([&](double t) { return t * zonalY(l, t); }, c, 1.0);
            EXPECT_NEAR(zonal[l], integral, 2e-6) << degrees << " deg, band " << l;
        }
    }
    glm::vec3 at90 = gpu::shConeCosineZonal(0.0f);
    EXPECT_FLOAT_EQ(at90.x, gpu::SH_COSINE_Z0);
    EXPECT_FLOAT_EQ(at90.y, gpu::SH_COSINE_Z1);
    EXPECT_FLOAT_EQ(at90.z, gpu::SH_COSINE_Z2);
    // Wider than a hemisphere, the clamp already cuts the lobe at 90 degrees.
    glm::vec3 at120 = gpu::shConeCosineZonal(float(std::cos(120.0 * kPi / 180.0)));
    EXPECT_FLOAT_EQ(at120.x, gpu::SH_COSINE_Z0);
    EXPECT_FLOAT_EQ(at120.z, gpu::SH_COSINE_Z2);
}

TEST(Sh, TiltedConeLobeProjectionMatchesIntegration) {
    glm::vec3 n = glm::normalize(glm::vec3(-0.2f, 0.5f, 0.8f));
    float c = std::cos(float(40.0 * kPi / 180.0));
    gpu::SH9 code = gpu::shConeCosine3(n, c);
    for (int i = 0; i < 9; ++i) {
        double projected = integrateSphere(
            [&](glm::vec3 w) {
                double t = glm::dot(n, w);
                return t >= c ? t * gpu::shBasis3(w).c[i] : 0.0;
            },
            2000, 800);
        EXPECT_NEAR(code.c[i], projected, 5e-4) << "index " << i;
    }
}

TEST(Sh, NineCoefficientIrradianceMatchesIntegration) {
    // For a radiance that is itself 9-coefficient, the A_l formula is exact.
    std::mt19937 rng(11);
    gpu::SH9 radiance = randomSh9(rng);
    for (int trial = 0; trial < 4; ++trial) {
        glm::vec3 n = randomUnit(rng);
        double integral = integrateSphere(
            [&](glm::vec3 w) { return gpu::shEvaluate3(radiance, w) * std::max(0.0, double(glm::dot(n, w))); }, 2000,
            800);
        EXPECT_NEAR(gpu::shIrradiance3(radiance, n), integral, 1e-3);
        EXPECT_NEAR(gpu::shIrradiance3ClosedForm(radiance, n), integral, 1e-3);
    }
}

TEST(Sh, ClosedFormAgreesWithAlForm) {
    const double published[5] = {0.429043, 0.511664, 0.743125, 0.886227, 0.247708};
    const float code[5] = {gpu::SH_RH_C1, gpu::SH_RH_C2, gpu::SH_RH_C3, gpu::SH_RH_C4, gpu::SH_RH_C5};
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(code[i], published[i], 1.5e-6) << "c" << i + 1;

    std::mt19937 rng(5);
    for (int trial = 0; trial < 100; ++trial) {
        gpu::SH9 radiance = randomSh9(rng);
        glm::vec3 n = randomUnit(rng);
        EXPECT_NEAR(gpu::shIrradiance3(radiance, n), gpu::shIrradiance3ClosedForm(radiance, n), 1e-5);
        gpu::SH9Color color;
        for (int i = 0; i < 9; ++i) color.c[i] = glm::vec3(radiance.c[i], 2.0f * radiance.c[i], -radiance.c[i]);
        glm::vec3 a = gpu::shIrradiance3(color, n);
        glm::vec3 b = gpu::shIrradiance3ClosedForm(color, n);
        float scalar = gpu::shIrradiance3(radiance, n);
        EXPECT_NEAR(a.y, 2.0f * scalar, 1e-5);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 2e-5);
    }
}

TEST(Sh, TwoBandIrradianceFromIntensityFacesAgainstTheNormal) {
    // Light travelling along +Y (intensity lobe facing +Y) lands on a surface facing -Y.
    const float cellSize = 0.5f;
    glm::vec4 intensity = gpu::shClampedCosine2(glm::vec3(0, 1, 0)) * 3.0f;
    for (glm::vec3 n : {glm::vec3(0, -1, 0), glm::vec3(0, 1, 0), glm::normalize(glm::vec3(1, -1, 0.5f))}) {
        double integral = integrateSphere([&](glm::vec3 w) {
            return gpu::shEvaluate2(intensity, w) * std::max(0.0, -double(glm::dot(n, w)));
        });
        EXPECT_NEAR(gpu::shIrradianceFromIntensity2(intensity, n, cellSize), integral / (cellSize * cellSize), 1e-3);
    }
    EXPECT_GT(gpu::shIrradianceFromIntensity2(intensity, glm::vec3(0, -1, 0), cellSize),
              gpu::shIrradianceFromIntensity2(intensity, glm::vec3(0, 1, 0), cellSize));
    // shIrradiance2 takes radiance indexed by where light comes from: the same integral facing +n.
    glm::vec4 radiance = gpu::shBasis2(glm::vec3(1, 0, 0));
    glm::vec3 n = glm::normalize(glm::vec3(1, 2, 0));
    double integral = integrateSphere([&](glm::vec3 w) {
        return gpu::shEvaluate2(radiance, w) * std::max(0.0, double(glm::dot(n, w)));
    });
    EXPECT_NEAR(gpu::shIrradiance2(radiance, n), integral, 1e-4);
}

// ---- environment maps

TEST(ShEnvironment, MappingFollowsDocumentedAxesAndRoundTrips) {
    auto expectDirection = [](glm::vec2 uv, glm::vec3 expected) {
        glm::vec3 d = lpv::directionFromLatLong(uv);
        EXPECT_NEAR(glm::distance(d, expected), 0.0f, 1e-6f) << uv.x << "," << uv.y;
    };
    expectDirection({0.3f, 0.0f}, {0, 1, 0});
    expectDirection({0.3f, 1.0f}, {0, -1, 0});
    expectDirection({0.0f, 0.5f}, {0, 0, 1});
    expectDirection({0.25f, 0.5f}, {1, 0, 0});
    expectDirection({0.5f, 0.5f}, {0, 0, -1});
    expectDirection({0.75f, 0.5f}, {-1, 0, 0});
    std::mt19937 rng(3);
    for (int i = 0; i < 100; ++i) {
        glm::vec3 d = randomUnit(rng);
        glm::vec3 back = lpv::directionFromLatLong(lpv::latLongFromDirection(d));
        EXPECT_NEAR(glm::distance(d, back), 0.0f, 1e-5f);
    }
}

TEST(ShEnvironment, TexelSolidAnglesSumToFourPi) {
    const uint32_t width = 16, height = 8;
    double sum = 0.0;
    for (uint32_t y = 0; y < height; ++y) sum += width * lpv::latLongTexelSolidAngle(y, width, height);
    EXPECT_NEAR(sum, 4.0 * kPi, 1e-12);
    // Close to the midpoint form (2 pi / W)(pi / H) sin(theta) for a fine map.
    const uint32_t fine = 512;
    double theta = kPi * (100 + 0.5) / fine;
    EXPECT_NEAR(lpv::latLongTexelSolidAngle(100, 2 * fine, fine) /
                    ((2 * kPi / (2 * fine)) * (kPi / fine) * std::sin(theta)),
                1.0, 1e-5);
}

TEST(ShEnvironment, ConstantEnvironmentGivesPiTimesRadiance) {
    // Band 0 is exact (the texel solid angles sum to 4 pi); band 2 picks up the O(1 / H^2)
    // midpoint error of sampling 3 cos^2(theta) - 1 at row centres, about 1e-3 at H = 32 and
    // 4e-5 relative at H = 256.
    const glm::vec3 radiance(0.5f, 1.0f, 2.0f);
    lpv::LatLongImage image{512, 256, {}};
    for (uint32_t i = 0; i < image.width * image.height; ++i) {
        image.rgb.insert(image.rgb.end(), {radiance.x, radiance.y, radiance.z});
    }
    gpu::SH9Color sh = lpv::projectLatLong(image, "constant");
    EXPECT_NEAR(sh.c[0].y, std::sqrt(4.0 * kPi) * radiance.y, 1e-6);
    std::mt19937 rng(13);
    for (int trial = 0; trial < 20; ++trial) {
        glm::vec3 n = randomUnit(rng);
        glm::vec3 a = lpv::environmentIrradiance(sh, n);
        glm::vec3 b = gpu::shIrradiance3ClosedForm(sh, n);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(a[k], kPi * radiance[k], 1e-4 * kPi * radiance[k]);
            EXPECT_NEAR(b[k], kPi * radiance[k], 1e-4 * kPi * radiance[k]);
        }
    }
}

TEST(ShEnvironment, SingleBrightTexelMatchesClampedCosineLobe) {
    const uint32_t width = 128, height = 64, texelX = 40, texelY = 20;
    const float radiance = 1000.0f;
    lpv::LatLongImage image{width, height, std::vector<float>(width * height * 3, 0.0f)};
    for (int k = 0; k < 3; ++k) image.rgb[(texelY * width + texelX) * 3 + k] = radiance;
    gpu::SH9Color sh = lpv::projectLatLong(image, "one texel");

    glm::vec3 light = lpv::directionFromLatLong({(texelX + 0.5f) / width, (texelY + 0.5f) / height});
    double power = radiance * lpv::latLongTexelSolidAngle(texelY, width, height);  // L * Omega
    double error3 = truncationError(3);
    std::mt19937 rng(17);
    for (int trial = 0; trial < 100; ++trial) {
        glm::vec3 n = randomUnit(rng);
        double t = glm::dot(n, light);
        double exact = power * std::max(0.0, t);  // a tiny source: E = L Omega max(0, n.l)
        float e = lpv::environmentIrradiance(sh, n).x;
        EXPECT_NEAR(e, power * truncatedCosine(3, t), 1e-5 * power);
        EXPECT_LE(std::abs(e - exact), (error3 + 1e-5) * power);
    }
}

TEST(ShEnvironment, ProjectionRecoversBandLimitedMap) {
    // A map painted with a known 9-coefficient function projects back onto those coefficients.
    std::mt19937 rng(19);
    gpu::SH9 truth = randomSh9(rng);
    lpv::LatLongImage image{256, 128, {}};
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            glm::vec3 d = lpv::directionFromLatLong({(x + 0.5f) / image.width, (y + 0.5f) / image.height});
            float v = gpu::shEvaluate3(truth, d);
            image.rgb.insert(image.rgb.end(), {v, -v, 0.0f});
        }
    }
    gpu::SH9Color sh = lpv::projectLatLong(image, "band limited");
    for (int i = 0; i < 9; ++i) {
        EXPECT_NEAR(sh.c[i].x, truth.c[i], 2e-3) << "index " << i;
        EXPECT_NEAR(sh.c[i].y, -truth.c[i], 2e-3) << "index " << i;
        EXPECT_EQ(sh.c[i].z, 0.0f);
    }
}

TEST(ShEnvironment, BadMapsThrowInputErrorNamingTheSource) {
    lpv::LatLongImage empty{0, 4, {}};
    EXPECT_THROW(lpv::projectLatLong(empty, "sky.exr"), lpv::InputError);
    lpv::LatLongImage shortData{4, 2, std::vector<float>(10, 1.0f)};
    try {
        lpv::projectLatLong(shortData, "sky.exr");
        FAIL() << "expected InputError";
    } catch (const lpv::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("sky.exr"), std::string::npos);
    }
    lpv::LatLongImage withNan{4, 2, std::vector<float>(24, 1.0f)};
    withNan.rgb[7] = std::nanf("");
    EXPECT_THROW(lpv::projectLatLong(withNan, "sky.exr"), lpv::InputError);
}
