// The interactive app's error panel: a path-traced reference (an EXR the toolkit made for this
// scene and camera), the frame's error against it with the toolkit's definitions (lpvlab
// metrics: energy ratio = mean(frame) / mean(reference), NRMSE = RMSE / mean(reference), over all
// channels of the linear HDR images), and the comparison images the window shows over the frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "color/color.h"
#include "io/image_io.h"
#include "renderer/host_image.h"

namespace lpv {

struct ReferenceError {
    double energyRatio = 0.0;
    double nrmse = 0.0;
};

enum class CompareMode { Off, Split, Difference, Heatmap };
CompareMode parseCompareMode(const std::string& name);  // off, split, difference, heatmap
const char* compareModeName(CompareMode mode);

// How the frame was tone mapped, so that the reference is shown the same way.
struct DisplayMapping {
    float exposureScale = 1.0f;
    gpu::ToneCurve curve = gpu::makeToneCurve(TONEMAP_FILMIC_HEJL, 11.2f, 1.0f);
    std::vector<float> filmCurve = builtinFilmCurve();  // the duiker operator's table
};

class ReferenceComparison {
public:
    // Throws InputError for a missing or malformed EXR; the previous reference stays.
    void load(const std::string& path);
    bool loaded() const { return !path_.empty(); }
    const std::string& path() const { return path_; }
    uint32_t width() const { return reference_.width; }
    uint32_t height() const { return reference_.height; }

    // The frame's error; nullopt with `why` set when the sizes differ or the reference is black.
    std::optional<ReferenceError> score(const HostImage& hdr, std::string& why) const;

    // RGBA8 display values of the comparison image, the frame's size: Split shows the reference
    // tone mapped like the frame; Difference |frame - reference| tone mapped the same way;
    // Heatmap |frame - reference| / mean(reference), luminance, from black (0) through red and
    // yellow to white (>= 1). Empty for Off or a size mismatch.
    std::vector<uint8_t> overlay(CompareMode mode, const HostImage& hdr, const DisplayMapping& mapping) const;

private:
    std::string path_;
    FloatRgbImage reference_;
    double referenceMean_ = 0.0;
};

}  // namespace lpv
