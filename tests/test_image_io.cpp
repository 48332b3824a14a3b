// Image I/O: PNG and EXR round trips in a temporary folder, and clear errors for missing or
// garbage files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfRgbaFile.h>

#include "io/image_io.h"

#include "test_support.h"

using lpv::test::errorOf;

namespace {

class ImageIoTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("lpv_image_io_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string pathOf(const std::string& name) const { return (dir / name).string(); }
    std::string writeGarbage(const std::string& name) const {
        std::string path = pathOf(name);
        std::ofstream(path, std::ios::binary) << "this is not an image file at all\x01\x02\x03";
        return path;
    }
    std::filesystem::path dir;
};


bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

TEST_F(ImageIoTest, PngRoundTripIsExact) {
    const uint32_t width = 7, height = 5;  // odd sizes catch stride mistakes
    std::vector<uint8_t> rgba(width * height * 4);
    for (size_t i = 0; i < rgba.size(); ++i) {
        rgba[i] = uint8_t((i * 37 + 11) % 256);
    }
    std::string path = pathOf("round.png");
    lpv::writePng(path, width, height, rgba.data());
    lpv::Rgba8Image image = lpv::readPng(path);
    EXPECT_EQ(image.width, width);
    EXPECT_EQ(image.height, height);
    EXPECT_EQ(image.rgba, rgba);
}

TEST_F(ImageIoTest, ExrFloatRoundTripIsBitExact) {
    const uint32_t width = 9, height = 4;
    std::vector<float> rgb(width * height * 3);
    for (size_t i = 0; i < rgb.size(); ++i) {
        // Values a half-float file could not hold: tiny, huge, and with full mantissas.
        rgb[i] = float(std::pow(1.37, double(i) - 50.0)) * (i % 2 ? 1.0f : -1.0f) + 1e-7f * float(i);
    }
    rgb[0] = 0.0f;
    rgb[1] = 1e30f;
    rgb[2] = std::numeric_limits<float>::denorm_min();
    std::string path = pathOf("round.exr");
    lpv::writeExr(path, width, height, rgb.data(), 3);
    lpv::FloatRgbImage image = lpv::readExr(path);
    EXPECT_EQ(image.width, width);
    EXPECT_EQ(image.height, height);
    ASSERT_EQ(image.rgb.size(), rgb.size());
    EXPECT_EQ(std::memcmp(image.rgb.data(), rgb.data(), rgb.size() * sizeof(float)), 0);

    // The file really is float32 with ZIP compression.
    Imf::InputFile file(path.c_str());
    EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
    for (const char* name : {"R", "G", "B"}) {
        ASSERT_NE(file.header().channels().findChannel(name), nullptr) << name;
        EXPECT_EQ(file.header().channels().findChannel(name)->type, Imf::FLOAT) << name;
    }
}

TEST_F(ImageIoTest, ExrFromRgbaSkipsAlpha) {
    std::vector<float> rgba = {1.5f, 2.5f, 3.5f, 9.0f, -1.0f, 0.25f, 100.0f, 9.0f};
    std::string path = pathOf("rgba.exr");
    lpv::writeExr(path, 2, 1, rgba.data(), 4);
    lpv::FloatRgbImage image = lpv::readExr(path);
    EXPECT_EQ(image.rgb, (std::vector<float>{1.5f, 2.5f, 3.5f, -1.0f, 0.25f, 100.0f}));
}

TEST_F(ImageIoTest, ReadsHalfExr) {
    // Written with the library's half-only RGBA interface, independently of writeExr.
    std::string path = pathOf("half.exr");
    std::vector<Imf::Rgba> pixels = {Imf::Rgba(0.5f, 1.0f, 2.0f, 1.0f), Imf::Rgba(0.125f, 64.0f, 0.0f, 1.0f)};
    {
        Imf::RgbaOutputFile out(path.c_str(), 2, 1, Imf::WRITE_RGBA);
        out.setFrameBuffer(pixels.data(), 1, 2);
        out.writePixels(1);
    }
    lpv::FloatRgbImage image = lpv::readExr(path);
    EXPECT_EQ(image.width, 2u);
    EXPECT_EQ(image.height, 1u);
    EXPECT_EQ(image.rgb, (std::vector<float>{0.5f, 1.0f, 2.0f, 0.125f, 64.0f, 0.0f}));
}

TEST_F(ImageIoTest, MissingFilesThrowNamingTheFile) {
    std::string missing = pathOf("missing.png");
    EXPECT_EQ(errorOf([&] { lpv::readPng(missing); }), missing + ": cannot open");
    std::string missingExr = pathOf("missing.exr");
    EXPECT_EQ(errorOf([&] { lpv::readExr(missingExr); }), missingExr + ": cannot open");
}

TEST_F(ImageIoTest, GarbageFilesThrowNamingTheFile) {
    std::string png = writeGarbage("garbage.png");
    EXPECT_TRUE(startsWith(errorOf([&] { lpv::readPng(png); }), png + ": cannot read PNG"));
    std::string exr = writeGarbage("garbage.exr");
    std::string message = errorOf([&] { lpv::readExr(exr); });
    EXPECT_TRUE(startsWith(message, exr + ": cannot read EXR")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST_F(ImageIoTest, UnwritablePathsThrowNamingTheFile) {
    std::string path = pathOf("no_such_dir/out.png");
    std::vector<uint8_t> rgba(4, 255);
    EXPECT_TRUE(startsWith(errorOf([&] { lpv::writePng(path, 1, 1, rgba.data()); }), path + ": cannot write PNG"));
    std::string exr = pathOf("no_such_dir/out.exr");
    std::vector<float> rgb(3, 1.0f);
    EXPECT_TRUE(startsWith(errorOf([&] { lpv::writeExr(exr, 1, 1, rgb.data(), 3); }), exr + ": cannot write EXR"));
    EXPECT_TRUE(startsWith(errorOf([&] { lpv::writeExr(pathOf("two.exr"), 1, 1, rgb.data(), 2); }),
                           pathOf("two.exr") + ": cannot write EXR with 2 channels"));
}
