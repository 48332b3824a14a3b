// 9-coefficient SH of a lat-long (equirectangular) environment map, and its irradiance
// (Ramamoorthi and Hanrahan 2001, "An efficient representation for irradiance environment maps").
//
// Mapping (world frame, +Y up): texel (x, y) of a W x H map, row 0 at the top, has its centre at
// u = (x + 0.5) / W, v = (y + 0.5) / H, polar angle theta = pi v from +Y and azimuth phi = 2 pi u
// from +Z towards +X:
//     direction = (sin(theta) sin(phi), cos(theta), sin(theta) cos(phi)).
// So the top row looks up, the image centre looks down -Z (the default camera's view) and
// u = 0.25 looks along +X. The direction points from the scene towards the environment: a texel
// holds the radiance arriving from that direction.
#pragma once

#include <cstdint>
#include <string>

#include "io/image_io.h"
#include <vector>

#include <glm/glm.hpp>

#include "sh.h"

namespace lpv {

// Linear RGB radiance, row-major, row 0 at the top, 3 floats per texel.
struct LatLongImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgb;
};

// The direction the centre of a point (u, v) in [0, 1]^2 of the map looks along (unit length).
glm::vec3 directionFromLatLong(glm::vec2 uv);

// Inverse of directionFromLatLong for a unit direction; u in [0, 1), v in [0, 1].
glm::vec2 latLongFromDirection(glm::vec3 direction);

// Solid angle of one texel of row y: the exact area of the row's band on the unit sphere split
// over W texels, (2 pi / W) (cos theta_top - cos theta_bottom). This is the midpoint form
// (2 pi / W)(pi / H) sin(theta) up to O(1 / H^2), and makes the texels sum to exactly 4 pi.
double latLongTexelSolidAngle(uint32_t y, uint32_t width, uint32_t height);

// Projects the map onto the 9-coefficient basis of sh.h: sum over texels of radiance *
// Y_lm(texel centre direction) * texel solid angle. Throws InputError naming `sourceName` when the
// size is zero, the data size does not match, or a texel is not finite.
gpu::SH9Color projectLatLong(const LatLongImage& image, const std::string& sourceName);

// Reads a lat-long EXR (io/image_io.h readLatLongExr) and projects it (projectLatLong). Every
// failure (missing, unreadable or malformed file, not 2:1, non-finite texels) throws InputError
// naming the file.
gpu::SH9Color loadEnvironmentSh(const std::string& path);

// The lat-long map ambient.environment names, as linear RGB: with encoding "float" an EXR
// (readLatLongExr), else an 8-bit RGBA PNG in that HDR encoding (rgbm, rgbd, rgbe, logluv;
// color/hdr_encoding.h) with `range` for rgbm and rgbd, decoded texel by texel. Throws InputError
// naming the file (not 2:1, unreadable, unknown encoding).
FloatRgbImage readEnvironmentMap(const std::string& path, const std::string& encoding, float range);
// readEnvironmentMap, then projectLatLong.
gpu::SH9Color loadEnvironmentSh(const std::string& path, const std::string& encoding, float range);

// Irradiance E(n) = integral of L(w) max(0, n.w) for a unit normal n (A_l form of sh.h).
glm::vec3 environmentIrradiance(const gpu::SH9Color& radiance, glm::vec3 normal);

}  // namespace lpv
