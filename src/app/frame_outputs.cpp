#include "app/frame_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "io/image_io.h"

namespace lpv {

void writeDisplayPng(const std::string& path, const HostImage& display) {
    std::vector<uint8_t> rgba(display.pixels.size());
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(std::lround(std::clamp(display.pixels[i], 0.0f, 1.0f) * 255.0f));
    writePng(path, display.width, display.height, rgba.data());
}

void writeImageExr(const std::string& path, const HostImage& image) {
    if (image.channels == 1) {  // depth: written as grey RGB so every reader handles it
        std::vector<float> rgb;
        rgb.reserve(image.pixels.size() * 3);
        for (float v : image.pixels) rgb.insert(rgb.end(), {v, v, v});
        writeExr(path, image.width, image.height, rgb.data(), 3);
    } else {
        writeExr(path, image.width, image.height, image.pixels.data(), image.channels);
    }
}

}  // namespace lpv
