// Writing the frame's read-back images: the display image as PNG, linear images as EXR (for
// `lpv render` and the interactive app's screenshots).
#pragma once

#include <string>

#include "renderer/host_image.h"

namespace lpv {

// RGBA 0..1 floats (Renderer::readback("display")) as an 8-bit PNG.
void writeDisplayPng(const std::string& path, const HostImage& display);
// 3- or 4-channel linear images as float EXR; 1-channel ones (depth) as grey RGB.
void writeImageExr(const std::string& path, const HostImage& image);

}  // namespace lpv
