#include "color/color_grading.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "config/config.h"
#include "core/input_error.h"
#include "core/number_text.h"
#include "core/repository_path.h"

namespace lpv {

GradingLut identityGradingLut() {
    GradingLut lut;
    lut.size = 2;
    for (uint32_t z = 0; z < 2; ++z)
        for (uint32_t y = 0; y < 2; ++y)
            for (uint32_t x = 0; x < 2; ++x) lut.entries.push_back(gpu::vec3(float(x), float(y), float(z)));
    return lut;
}

GradingLut loadCubeLut(const std::string& path, const std::string& key) {
    const std::string where = key + ": '" + path + "'";
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(key + ": cannot open '" + path + "'");
    GradingLut lut;
    std::string line;
    size_t lineNumber = 0;
    constexpr size_t kMaxLineLength = 4096;  // a .cube line holds a keyword or three numbers
    auto fail = [&](const std::string& why) {
        throw InputError(where + " line " + std::to_string(lineNumber) + ": " + why);
    };
    auto readTriple = [&](std::istringstream& words) {
        double v[3];
        for (double& value : v) {
            std::string word;
            if (!(words >> word)) fail("expected three numbers");
            const std::optional<double> parsed = parseFiniteNumber(word);
            if (!parsed || std::fabs(*parsed) > 1e6) fail("'" + word + "' is not a finite number");
            value = *parsed;
        }
        std::string extra;
        if (words >> extra) fail("more than three numbers");
        return gpu::vec3(float(v[0]), float(v[1]), float(v[2]));
    };
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.size() > kMaxLineLength) fail("line too long");
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string first;
        if (!(words >> first)) continue;
        if (first == "TITLE") continue;
        if (first == "LUT_1D_SIZE") fail("1-D tables are not supported (give a LUT_3D_SIZE table)");
        if (first == "LUT_3D_SIZE") {
            long size = 0;
            if (!(words >> size) || size < 2 || size > long(kMaxGradingLutSize))
                fail("LUT_3D_SIZE must be 2 to " + std::to_string(kMaxGradingLutSize));
            if (lut.size != 0) fail("a second LUT_3D_SIZE");
            lut.size = uint32_t(size);
            lut.entries.reserve(size_t(size) * size * size);
            continue;
        }
        if (first == "DOMAIN_MIN" || first == "DOMAIN_MAX") {
            (first == "DOMAIN_MIN" ? lut.domainMin : lut.domainMax) = readTriple(words);
            continue;
        }
        // A data line: the keyword read was its first number.
        if (lut.size == 0) fail("entries before LUT_3D_SIZE (or an unknown keyword '" + first + "')");
        if (lut.entries.size() == size_t(lut.size) * lut.size * lut.size) fail("more entries than LUT_3D_SIZE^3");
        std::istringstream whole(line);
        lut.entries.push_back(readTriple(whole));
    }
    if (lut.size == 0) throw InputError(where + ": no LUT_3D_SIZE line");
    const size_t expected = size_t(lut.size) * lut.size * lut.size;
    if (lut.entries.size() != expected)
        throw InputError(where + ": " + std::to_string(lut.entries.size()) + " entries, LUT_3D_SIZE " +
                         std::to_string(lut.size) + " needs " + std::to_string(expected));
    for (int c = 0; c < 3; ++c)
        if (!(lut.domainMax[c] > lut.domainMin[c])) throw InputError(where + ": DOMAIN_MAX must exceed DOMAIN_MIN");
    return lut;
}

GradingLuts loadGradingLuts(const Config& config) {
    GradingLuts luts;
    if (!config.gradingLut.empty()) luts.a = loadCubeLut(resolveRepositoryPath(config.gradingLut), "post.grading_lut");
    if (!config.gradingLutB.empty()) luts.b = loadCubeLut(resolveRepositoryPath(config.gradingLutB), "post.grading_lut_b");
    return luts;
}

gpu::ColorGradingParams gradingParamsFor(const Config& config, const GradingLuts& luts, uint32_t width, uint32_t height) {
    const GradingLut& b = luts.b.size != 0 ? luts.b : luts.a;  // B's domain is unused without B
    return gpu::ColorGradingParams{.width = width,
                                   .height = height,
                                   .lutSizeA = luts.a.size,
                                   .lutSizeB = luts.b.size,
                                   .domainMinA = gpu::vec4(luts.a.domainMin, 0.0f),
                                   .domainMaxA = gpu::vec4(luts.a.domainMax, 0.0f),
                                   .domainMinB = gpu::vec4(b.domainMin, 0.0f),
                                   .domainMaxB = gpu::vec4(b.domainMax, 0.0f),
                                   .blend = luts.b.size != 0 ? config.gradingBlend : 0.0f,
                                   .inBlack = config.levelsInBlack,
                                   .inWhite = config.levelsInWhite,
                                   .gamma = config.levelsGamma,
                                   .outBlack = config.levelsOutBlack,
                                   .outWhite = config.levelsOutWhite};
}

gpu::vec3 sampleGradingLut(const GradingLut& lut, gpu::vec3 display) {
    const gpu::vec3 coordinate = gpu::gradingLutCoordinate(display, lut.domainMin, lut.domainMax, lut.size);
    const gpu::vec3 corner = gpu::gradingLutCorner(coordinate, lut.size);
    const gpu::vec3 w = coordinate - corner;
    const uint32_t x = uint32_t(corner.x), y = uint32_t(corner.y), z = uint32_t(corner.z), n = lut.size;
    auto at = [&](uint32_t dx, uint32_t dy, uint32_t dz) {
        return lut.entries[gpu::gradingLutIndex(x + dx, y + dy, z + dz, n)];
    };
    return gpu::gradingTrilinear(at(0, 0, 0), at(1, 0, 0), at(0, 1, 0), at(1, 1, 0), at(0, 0, 1), at(1, 0, 1),
                                 at(0, 1, 1), at(1, 1, 1), w);
}

gpu::vec3 gradeColor(gpu::vec3 display, const GradingLuts& luts, const gpu::ColorGradingParams& params) {
    const gpu::vec3 fromA = sampleGradingLut(luts.a, display);
    const gpu::vec3 fromB = luts.b.size != 0 ? sampleGradingLut(luts.b, display) : fromA;
    return gpu::finishGrade(fromA, fromB, params.blend, params.inBlack, params.inWhite, params.gamma, params.outBlack,
                            params.outWhite);
}

}  // namespace lpv
