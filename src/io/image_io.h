// Image files: 8-bit RGBA PNG (screenshots, goldens) and float32 RGB OpenEXR (HDR output and
// references). Every failure throws InputError naming the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace lpv {

struct Rgba8Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4, rows top to bottom
};

struct FloatRgbImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgb;  // width * height * 3, rows top to bottom, linear
};

// Writes width * height RGBA8 pixels (rows top to bottom, tightly packed).
void writePng(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba8);

// Reads a PNG of any bit depth or channel count, converted to 8-bit RGBA.
Rgba8Image readPng(const std::string& path);

// Writes float32 R, G, B channels with ZIP compression (lossless; also what the FLIP tooling
// decodes correctly). `pixels` holds `channels` (3 or 4) floats per pixel; a fourth channel
// is skipped, since the renderer's HDR outputs have no meaningful alpha.
void writeExr(const std::string& path, uint32_t width, uint32_t height, const float* pixels, uint32_t channels);

// Reads R, G, B (half, float or uint) of a scan-line or tiled EXR as float. A luminance-only
// file (channel Y) is read as grey. Missing colour channels are an error.
FloatRgbImage readExr(const std::string& path);

// Reads a lat-long (equirectangular) environment map: readExr, then checks the 2:1 shape that
// the mapping of src/lpv/sh_environment.h assumes (width = 2 * height, at least 2x1). A map of
// any other shape throws InputError naming the file and its size.
FloatRgbImage readLatLongExr(const std::string& path);

}  // namespace lpv
