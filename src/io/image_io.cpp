#include "io/image_io.h"

#include <algorithm>
#include <climits>
#include <exception>
#include <fstream>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

// stb is compiled privately into this file with static linkage: libtinygltf only references
// stb symbols (it expects libstb), and other translation units may define their own
// implementation, so exported stb symbols here could clash or silently interpose.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace lpv {

namespace {

void checkSize(const std::string& path, uint32_t width, uint32_t height, uint32_t bytesPerPixel) {
    if (width == 0 || height == 0 || uint64_t(width) * bytesPerPixel > uint64_t(INT_MAX) ||
        height > uint32_t(INT_MAX)) {
        throw InputError(path + ": cannot write a " + std::to_string(width) + "x" + std::to_string(height) + " image");
    }
}

void checkReadable(const std::string& path) {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) {
        throw InputError(path + ": cannot open");
    }
}

// Library messages may span lines; ours are one line.
std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

}  // namespace

void writePng(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba8) {
    checkSize(path, width, height, 4);
    int rowBytes = int(width) * 4;
    if (!stbi_write_png(path.c_str(), int(width), int(height), 4, rgba8, rowBytes)) {
        throw InputError(path + ": cannot write PNG");
    }
}

Rgba8Image readPng(const std::string& path) {
    checkReadable(path);
    int width = 0;
    int height = 0;
    int fileChannels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &fileChannels, 4);
    if (!pixels) {
        throw InputError(path + ": cannot read PNG (" + std::string(stbi_failure_reason()) + ")");
    }
    Rgba8Image image;
    image.width = uint32_t(width);
    image.height = uint32_t(height);
    image.rgba.assign(pixels, pixels + size_t(width) * size_t(height) * 4);
    stbi_image_free(pixels);
    return image;
}

void writeExr(const std::string& path, uint32_t width, uint32_t height, const float* pixels, uint32_t channels) {
    if (channels != 3 && channels != 4) {
        throw InputError(path + ": cannot write EXR with " + std::to_string(channels) + " channels (need 3 or 4)");
    }
    checkSize(path, width, height, channels * uint32_t(sizeof(float)));
    try {
        Imf::Header header(static_cast<int>(width), static_cast<int>(height));
        header.compression() = Imf::ZIP_COMPRESSION;
        const char* names[3] = {"R", "G", "B"};
        const size_t xStride = sizeof(float) * channels;
        const size_t yStride = xStride * width;
        Imf::FrameBuffer frameBuffer;
        for (int c = 0; c < 3; ++c) {
            header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
            // OpenEXR's Slice takes a mutable pointer but only reads from it when writing.
            char* base = reinterpret_cast<char*>(const_cast<float*>(pixels + c));
            frameBuffer.insert(names[c], Imf::Slice(Imf::FLOAT, base, xStride, yStride));
        }
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frameBuffer);
        file.writePixels(int(height));
    } catch (const std::exception& e) {
        throw InputError(path + ": cannot write EXR (" + oneLine(e.what()) + ")");
    }
}

FloatRgbImage readExr(const std::string& path) {
    checkReadable(path);
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i dataWindow = file.header().dataWindow();
        const int64_t width = int64_t(dataWindow.max.x) - dataWindow.min.x + 1;
        const int64_t height = int64_t(dataWindow.max.y) - dataWindow.min.y + 1;
        if (width <= 0 || height <= 0) {
            throw InputError(path + ": EXR has an empty data window");
        }
        const Imf::ChannelList& channelList = file.header().channels();
        const char* colourNames[3] = {"R", "G", "B"};
        bool hasColour = channelList.findChannel("R") && channelList.findChannel("G") && channelList.findChannel("B");
        bool hasLuminance = channelList.findChannel("Y") != nullptr;
        if (!hasColour && !hasLuminance) {
            throw InputError(path + ": EXR has no R, G, B (or Y) channels");
        }

        FloatRgbImage image;
        image.width = uint32_t(width);
        image.height = uint32_t(height);
        image.rgb.resize(size_t(width) * size_t(height) * 3);
        const size_t xStride = 3 * sizeof(float);
        const size_t yStride = xStride * size_t(width);
        Imf::FrameBuffer frameBuffer;
        // The library converts half and uint channels to the FLOAT slice type on read.
        for (int c = 0; c < 3; ++c) {
            const char* source = hasColour ? colourNames[c] : "Y";
            if (!hasColour && c > 0) {
                break;  // grey: read Y once, copy below
            }
            frameBuffer.insert(source, Imf::Slice::Make(Imf::FLOAT, image.rgb.data() + c, dataWindow, xStride, yStride));
        }
        file.setFrameBuffer(frameBuffer);
        file.readPixels(dataWindow.min.y, dataWindow.max.y);
        if (!hasColour) {
            for (size_t i = 0; i < image.rgb.size(); i += 3) {
                image.rgb[i + 1] = image.rgb[i];
                image.rgb[i + 2] = image.rgb[i];
            }
        }
        return image;
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path + ": cannot read EXR (" + oneLine(e.what()) + ")");
    }
}

FloatRgbImage readLatLongExr(const std::string& path) {
    FloatRgbImage image = readExr(path);
    if (image.width != 2 * image.height) {
        throw InputError(path + ": environment map is " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + ", a lat-long map must be twice as wide as it is high");
    }
    return image;
}

}  // namespace lpv
