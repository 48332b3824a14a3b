#include "lpv/lpv_reference.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "lpv_constants.h"
#include "sh.h"

namespace lpv {

namespace {

constexpr double kSqrtFourPi = 3.5449077018110318;  // integral over the sphere of c00 * Y00

bool isInRange(glm::ivec3 cell, int size) {
    return cell.x >= 0 && cell.y >= 0 && cell.z >= 0 && cell.x < size && cell.y < size && cell.z < size;
}

// The occlusion a face transfer sees: the geometry volume's blocking at the centre of the face
// shared by the two cells, evaluated in the transfer's direction, kept in [0, 1].
float occlusionAt(const gpu::LpvBlocking& faceBlocking, glm::vec3 direction) {
    return glm::clamp(gpu::lpvBlockingAt(faceBlocking, direction), 0.0f, 1.0f);
}

}  // namespace

glm::ivec3 GridPlacement::cellContaining(glm::vec3 world) const {
    return glm::ivec3(glm::floor(cellFromWorld(world)));
}

glm::ivec3 GridPlacement::geometryCellContaining(glm::vec3 world) const {
    // Geometry cell i covers light-cell coordinates [i + 0.5, i + 1.5).
    return glm::ivec3(glm::floor(cellFromWorld(world) - 0.5f));
}

bool GridPlacement::contains(glm::ivec3 cell) const {
    return isInRange(cell, size);
}

ShGrid::ShGrid(GridPlacement placement_) : placement(placement_) {
    assert(placement.size > 0 && placement.cellSize > 0.0f);
    for (auto& channel : channels) {
        channel.assign(placement.cellCount(), glm::vec4(0.0f));
    }
}

GeometryGrid::GeometryGrid(GridPlacement placement_, bool oriented_) : placement(placement_), oriented(oriented_) {
    assert(placement.size > 0 && placement.cellSize > 0.0f);
    blocking.assign(placement.cellCount(), gpu::lpvBlockingZero());
    reflectance.assign(placement.cellCount(), glm::vec4(0.0f));
}

// ---- injection

glm::ivec3 vplInjectionCell(const GridPlacement& placement, const Vpl& vpl, float normalOffsetCells) {
    glm::vec3 moved = vpl.position + vpl.normal * (normalOffsetCells * placement.cellSize);
    return placement.cellContaining(moved);
}

bool injectVpl(ShGrid& grid, const Vpl& vpl, float normalOffsetCells) {
    glm::ivec3 cell = vplInjectionCell(grid.placement, vpl, normalOffsetCells);
    if (!grid.placement.contains(cell)) {
        return false;
    }
    // A diffuse emitter of flux Phi has intensity Phi / pi * max(0, n.w); integral = Phi.
    glm::vec4 lobe = gpu::shClampedCosine2(vpl.normal) / gpu::SH_PI;
    for (int channel = 0; channel < 3; ++channel) {
        grid.at(channel, cell) += lobe * vpl.flux[channel];
    }
    return true;
}

bool injectSurfel(GeometryGrid& geometry, const Surfel& surfel) {
    glm::ivec3 cell = geometry.placement.geometryCellContaining(surfel.position);
    if (!geometry.placement.contains(cell)) {
        return false;
    }
    float cellArea = geometry.placement.cellSize * geometry.placement.cellSize;
    geometry.at(cell) = gpu::lpvBlockingAdd(geometry.at(cell),
                                            gpu::lpvSurfelBlocking(surfel.area / cellArea, surfel.normal, geometry.oriented));
    return true;
}

void clampBlocking(GeometryGrid& geometry) {
    for (gpu::LpvBlocking& cell : geometry.blocking) {
        cell = gpu::lpvClampBlocking(cell);
    }
}

namespace {

// Trilinear sample of one per-geometry-cell field (blocking or reflectance), zero outside.
template <typename Value>
Value sampleGeometryField(const GeometryGrid& geometry, const std::vector<Value>& field, glm::vec3 lightCellCoords,
                          Value zero, Value (*addScaled)(Value, Value, float)) {
    // Geometry cell g is centred at light-cell coordinate g + 1.
    glm::vec3 t = lightCellCoords - 1.0f;
    glm::vec3 base = glm::floor(t);
    glm::vec3 f = t - base;
    glm::ivec3 i0(base);
    Value sum = zero;
    for (int corner = 0; corner < 8; ++corner) {
        glm::ivec3 offset(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        float weight = (offset.x ? f.x : 1.0f - f.x) * (offset.y ? f.y : 1.0f - f.y) *
                       (offset.z ? f.z : 1.0f - f.z);
        glm::ivec3 cell = i0 + offset;
        if (weight != 0.0f && geometry.placement.contains(cell)) {
            sum = addScaled(sum, field[geometry.placement.linearIndex(cell)], weight);
        }
    }
    return sum;
}

glm::vec4 addScaledVec4(glm::vec4 sum, glm::vec4 value, float weight) { return sum + weight * value; }

gpu::LpvBlocking addScaledBlocking(gpu::LpvBlocking sum, gpu::LpvBlocking value, float weight) {
    return gpu::lpvBlockingAdd(sum, gpu::lpvBlockingScale(value, weight));
}

}  // namespace

gpu::LpvBlocking sampleGeometry(const GeometryGrid& geometry, glm::vec3 lightCellCoords) {
    return sampleGeometryField(geometry, geometry.blocking, lightCellCoords, gpu::lpvBlockingZero(), addScaledBlocking);
}

glm::vec3 sampleReflectance(const GeometryGrid& geometry, glm::vec3 lightCellCoords) {
    return glm::vec3(sampleGeometryField(geometry, geometry.reflectance, lightCellCoords, glm::vec4(0.0f), addScaledVec4));
}

void setReflectanceFromAlbedo(GeometryGrid& geometry, const std::vector<glm::vec3>& albedo) {
    assert(albedo.size() == geometry.blocking.size());
    for (size_t i = 0; i < albedo.size(); ++i) {
        geometry.reflectance[i] = glm::vec4(albedo[i] * gpu::lpvBlockingMean(geometry.blocking[i]), 0.0f);
    }
}

// ---- propagation

// Gather: every receiving cell, also the ring of cells just outside the grid (whose gathered flux
// is the flux that leaves), sums over its 6 neighbours and their 5 faces
//   Phi_f = omega_f * I_src(w_f) * (1 - occlusion_f),   re-emitted as Phi_f * lpvReemitLobe(kernel, f)
// (classic: Phi_f / pi * clampedCos(n_f); directional: Phi_f * Y(w_f), lpv_constants.h).
// I_src(w_f) is not clamped at zero. The 2-band intensity of a VPL is negative behind it (-1/4 of
// Phi / pi at w = -n), and clamping would turn that into extra light: band 0 would gain energy and
// the kernel would stop being linear. Unclamped, each neighbour's flux splits exactly among its 6
// receivers (the band-1 terms cancel over the 30 faces), which gives the uniform-field band-0 gain
// of exactly 1 (band-1 gain 0.36864318 classic, 1 directional), and makes
// injected = remaining + left + absorbed.
StepResult propagateStep(const ShGrid& input, const GeometryGrid* geometry, bool bounces, int kernel,
                         std::vector<ShGrid>* bounceBins) {
    const GridPlacement& placement = input.placement;
    assert(geometry == nullptr || geometry->placement.size == placement.size);
    StepResult result{ShGrid(placement)};
    const int n = placement.size;

    for (int z = -1; z <= n; ++z) {
        for (int y = -1; y <= n; ++y) {
            for (int x = -1; x <= n; ++x) {
                glm::ivec3 receiver(x, y, z);
                bool receiverInside = placement.contains(receiver);
                glm::vec4 gathered[3] = {glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(0.0f)};
                glm::dvec3 received(0.0);

                for (int d = 0; d < gpu::LPV_DIRECTION_COUNT; ++d) {
                    glm::ivec3 direction = gpu::LPV_DIRECTIONS[d];
                    glm::ivec3 source = receiver - direction;
                    if (!placement.contains(source)) {
                        continue;  // cells outside the grid are empty
                    }
                    glm::vec3 sharedFaceCentre = glm::vec3(receiver) + 0.5f - 0.5f * glm::vec3(direction);
                    // Multiple bounces: of the light the shared face blocks, the fraction `albedo`
                    // goes back into the source cell, facing where it came from. The face's albedo
                    // is its reflectance (albedo * mean blocking) over its mean blocking.
                    // The geometry at the shared face, sampled once for its 5 face transfers.
                    const gpu::LpvBlocking faceBlocking =
                        geometry ? sampleGeometry(*geometry, sharedFaceCentre) : gpu::lpvBlockingZero();
                    glm::vec3 albedo(0.0f);
                    if (bounces && geometry) {
                        float meanBlocking = gpu::lpvBlockingMean(faceBlocking);
                        if (meanBlocking > 0.0f) albedo = sampleReflectance(*geometry, sharedFaceCentre) / meanBlocking;
                    }
                    glm::vec4 bounceLobe = gpu::shClampedCosine2(-glm::vec3(direction)) / gpu::SH_PI;
                    ShGrid& bounceTarget =
                        bounceBins ? (*bounceBins)[size_t(gpu::lpvNormalBin(-glm::vec3(direction)))] : result.output;
                    for (int f = 0; f < gpu::LPV_FACES_PER_DIRECTION; ++f) {
                        int face = d * gpu::LPV_FACES_PER_DIRECTION + f;
                        glm::vec3 evalDirection = gpu::LPV_FACE_EVAL_DIRECTIONS[face];
                        float solidAngle = gpu::lpvFaceSolidAngle(f);
                        float occlusion =
                            geometry ? occlusionAt(faceBlocking, evalDirection) : 0.0f;
                        glm::vec4 reemitLobe = gpu::lpvReemitLobe(kernel, face);
                        for (int c = 0; c < 3; ++c) {
                            float incoming = solidAngle * gpu::shEvaluate2(input.at(c, source), evalDirection);
                            float transmitted = incoming * (1.0f - occlusion);
                            float reflected = incoming * occlusion * albedo[c];
                            gathered[c] += transmitted * reemitLobe;
                            received[c] += transmitted;
                            bounceTarget.at(c, source) += reflected * bounceLobe;
                            result.fluxAbsorbed[c] += double(incoming) * double(occlusion) - double(reflected);
                        }
                    }
                }

                if (receiverInside) {
                    for (int c = 0; c < 3; ++c) {
                        result.output.at(c, receiver) += gathered[c];
                    }
                } else {
                    result.fluxLeft += received;
                }
            }
        }
    }
    return result;
}

void accumulate(ShGrid& sum, const ShGrid& add) {
    assert(sum.placement.size == add.placement.size);
    for (int c = 0; c < 3; ++c) {
        for (size_t i = 0; i < sum.channels[c].size(); ++i) {
            sum.channels[c][i] += add.channels[c][i];
        }
    }
}

ShGrid propagate(const ShGrid& injected, const GeometryGrid* geometry, int steps, int occlusionFromStep, bool bounces,
                 int kernel) {
    ShGrid accumulated = injected;  // step 0
    ShGrid current = injected;
    for (int step = 1; step <= steps; ++step) {
        const GeometryGrid* stepGeometry = step >= occlusionFromStep ? geometry : nullptr;
        StepResult result = propagateStep(current, stepGeometry, bounces, kernel);
        accumulate(accumulated, result.output);
        current = std::move(result.output);
    }
    return accumulated;
}

// ---- self-exclusion

std::vector<ShGrid> makeNormalBins(const GridPlacement& placement) {
    return std::vector<ShGrid>(LPV_NORMAL_BINS, ShGrid(placement));
}

bool injectVplBinned(std::vector<ShGrid>& bins, const Vpl& vpl, float normalOffsetCells) {
    assert(bins.size() == LPV_NORMAL_BINS);
    return injectVpl(bins[size_t(gpu::lpvNormalBin(vpl.normal))], vpl, normalOffsetCells);
}

std::vector<ShGrid> propagateBins(const std::vector<ShGrid>& injected, const GeometryGrid* geometry, int steps,
                                  int occlusionFromStep, bool bounces, int kernel) {
    assert(injected.size() == LPV_NORMAL_BINS);
    std::vector<ShGrid> accumulated = injected;  // step 0
    std::vector<ShGrid> current = injected;
    for (int step = 1; step <= steps; ++step) {
        const GeometryGrid* stepGeometry = step >= occlusionFromStep ? geometry : nullptr;
        std::vector<ShGrid> next = makeNormalBins(injected[0].placement);
        for (size_t b = 0; b < current.size(); ++b) {
            StepResult result = propagateStep(current[b], stepGeometry, bounces, kernel, &next);
            accumulate(next[b], result.output);
        }
        for (size_t b = 0; b < next.size(); ++b) accumulate(accumulated[b], next[b]);
        current = std::move(next);
    }
    return accumulated;
}

ShGrid sumBins(const std::vector<ShGrid>& bins) {
    ShGrid sum = bins.at(0);
    for (size_t b = 1; b < bins.size(); ++b) accumulate(sum, bins[b]);
    return sum;
}

glm::vec3 irradianceExcludingOwnBin(const std::vector<ShGrid>& accumulatedBins, glm::vec3 world, glm::vec3 normal) {
    assert(accumulatedBins.size() == LPV_NORMAL_BINS);
    const size_t own = size_t(gpu::lpvNormalBin(normal));
    glm::vec3 sum(0.0f);
    for (size_t b = 0; b < accumulatedBins.size(); ++b)
        if (b != own) sum += irradianceAt(accumulatedBins[b], world, normal);
    return sum;
}

// ---- measurement and lookup

glm::dvec3 totalFlux(const ShGrid& grid) {
    glm::dvec3 flux(0.0);
    for (int c = 0; c < 3; ++c) {
        for (const glm::vec4& cell : grid.channels[c]) {
            flux[c] += kSqrtFourPi * double(cell.x);
        }
    }
    return flux;
}

glm::vec4 sampleTrilinear(const ShGrid& grid, int channel, glm::vec3 world) {
    const int n = grid.placement.size;
    // Continuous coordinates in which cell centres sit on integers, clamped to the edge centres.
    glm::vec3 t = glm::clamp(grid.placement.cellFromWorld(world) - 0.5f, glm::vec3(0.0f), glm::vec3(float(n - 1)));
    glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(t)), glm::ivec3(glm::max(n - 2, 0)));
    glm::vec3 f = t - glm::vec3(i0);
    glm::vec4 sum(0.0f);
    for (int corner = 0; corner < 8; ++corner) {
        glm::ivec3 offset(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        float weight = (offset.x ? f.x : 1.0f - f.x) * (offset.y ? f.y : 1.0f - f.y) *
                       (offset.z ? f.z : 1.0f - f.z);
        if (weight != 0.0f) {
            sum += weight * grid.at(channel, glm::min(i0 + offset, glm::ivec3(n - 1)));
        }
    }
    return sum;
}

glm::vec3 irradianceAt(const ShGrid& grid, glm::vec3 world, glm::vec3 normal) {
    glm::vec3 irradiance;
    for (int c = 0; c < 3; ++c) {
        irradiance[c] = gpu::shIrradianceFromIntensity2(sampleTrilinear(grid, c, world), normal,
                                                        grid.placement.cellSize);
    }
    return irradiance;
}

}  // namespace lpv
