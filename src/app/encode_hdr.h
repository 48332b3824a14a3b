// `lpv encode-hdr IN.exr OUT.png --encoding E [--range R]`: stores an HDR image (an environment
// map, usually) as an 8-bit RGBA PNG in an HDR encoding (color/hdr_encoding.h), and reports what
// the round trip keeps: the largest relative error over the texels within the encoding's range,
// and how many texels lie above (clipped) or below it.
#pragma once

#include <string>
#include <vector>

namespace lpv {

int runEncodeHdr(const std::vector<std::string>& args);

}  // namespace lpv
