// CPU reference of light propagation volumes (Kaplanyan and Dachsbacher 2010, "Cascaded light propagation volumes
// for real-time indirect illumination"; docs/LPV.md and docs/LPV_CALIBRATION.md): the ground truth the
// GPU shaders are tested against. Plain loops, float32 storage like the GPU, double only for the
// energy bookkeeping. It uses the SH code and the propagation table the shaders use
// (shaders/shared/sh.h, shaders/shared/lpv_constants.h).
//
// Conventions the GPU must follow exactly:
// - Cell coordinates: u = (world - origin) / cellSize. Light cell (i,j,k) covers [i, i+1) on each
//   axis; its centre is at u = (i + 0.5, j + 0.5, k + 0.5). Linear index x + N * (y + N * z).
// - ShGrid: per cell and colour channel one vec4 of 2-band SH of radiant intensity (W/sr), in the
//   sh.h order (Y00, Y1-1, Y10, Y11); I(w) is the intensity travelling in direction w. Three
//   arrays, one per channel (R, G, B), matching three RGBA 3-D images.
// - GeometryGrid: also N^3 cells, one blocking tensor each (gpu::LpvBlocking, lpv_blocking.h: the
//   blocking potential to band 2, B(w) = w^T Q w; band 0 only when not oriented). Geometry cell
//   (i,j,k) is centred on the corner shared by light cells i..i+1, j..j+1, k..k+1, i.e. at
//   u = (i + 1, j + 1, k + 1), and covers [i + 0.5, i + 1.5) on each axis. So it covers the light
//   grid except the half-cell slab at each min side, and reaches half a cell past each max side.
//   Geometry cells outside [0, N) read as empty (no blocking).
// - Flux of a cell (per channel): sqrt(4 pi) * c00, the integral over the sphere of the 2-band
//   intensity. For a VPL lobe it equals the VPL's flux exactly (band 1 integrates to zero).
// - Accumulation: accumulated = injected grid (step 0) + the outputs of steps 1..K.
// - Self-exclusion: one ShGrid per VPL normal bin (gpu::lpvNormalBin), LPV_NORMAL_BINS of them;
//   the GPU stores them one after the other in each buffer.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "lpv_blocking.h"
#include "lpv_constants.h"

namespace lpv {

// The propagation kernel the renderer uses by default (lpv.propagation = directional, with
// lpv.self_exclusion; docs/LPV_CALIBRATION.md).
inline constexpr int kDefaultPropagation = gpu::LPV_PROPAGATION_DIRECTIONAL;
// Whether the geometry volume keeps the surfels' orientation by default (lpv.oriented_blocking).
inline constexpr bool kDefaultOrientedBlocking = true;

// Where a light grid sits in the world. Its geometry grid uses the same placement.
struct GridPlacement {
    glm::vec3 origin{0.0f};  // world position of the light grid's min corner
    float cellSize = 1.0f;   // world edge length of one cell
    int size = 0;            // N: cells per axis

    glm::vec3 cellFromWorld(glm::vec3 world) const { return (world - origin) / cellSize; }
    glm::vec3 worldFromCell(glm::vec3 cell) const { return origin + cell * cellSize; }
    glm::vec3 cellCentreWorld(glm::ivec3 cell) const { return worldFromCell(glm::vec3(cell) + 0.5f); }
    // The light cell containing a world point; may lie outside the grid.
    glm::ivec3 cellContaining(glm::vec3 world) const;
    // The geometry cell containing a world point; may lie outside the grid.
    glm::ivec3 geometryCellContaining(glm::vec3 world) const;
    glm::vec3 geometryCellCentreWorld(glm::ivec3 cell) const { return worldFromCell(glm::vec3(cell) + 1.0f); }
    bool contains(glm::ivec3 cell) const;
    int cellCount() const { return size * size * size; }
    int linearIndex(glm::ivec3 cell) const { return cell.x + size * (cell.y + size * cell.z); }
};

struct ShGrid {
    explicit ShGrid(GridPlacement placement);

    glm::vec4& at(int channel, glm::ivec3 cell) { return channels[channel][placement.linearIndex(cell)]; }
    const glm::vec4& at(int channel, glm::ivec3 cell) const {
        return channels[channel][placement.linearIndex(cell)];
    }

    GridPlacement placement;
    std::array<std::vector<glm::vec4>, 3> channels;  // [R, G, B][linear index]
};

struct GeometryGrid {
    explicit GeometryGrid(GridPlacement placement, bool oriented = kDefaultOrientedBlocking);

    gpu::LpvBlocking& at(glm::ivec3 cell) { return blocking[placement.linearIndex(cell)]; }
    const gpu::LpvBlocking& at(glm::ivec3 cell) const { return blocking[placement.linearIndex(cell)]; }

    GridPlacement placement;                 // the light grid's placement (see the offset above)
    bool oriented = kDefaultOrientedBlocking;  // surfels block by orientation (band 2) or isotropically
    std::vector<gpu::LpvBlocking> blocking;  // [linear index]
    // Multiple bounces: rgb = albedo * mean blocking, the fraction of the light arriving at the
    // cell that it reflects (w unused). Zero unless set.
    std::vector<glm::vec4> reflectance;
};

// A virtual point light: a diffuse emitter of radiant flux `flux` (W per channel).
struct Vpl {
    glm::vec3 position;
    glm::vec3 normal;  // unit
    glm::vec3 flux;
};

// A surface element that blocks light: world position, unit normal, world area.
struct Surfel {
    glm::vec3 position;
    glm::vec3 normal;
    float area;
};

// ---- injection

// The light cell a VPL is injected into: its position moved normalOffsetCells cells along its
// normal (0.5 by default, as Kaplanyan 2009 suggests). May lie outside the grid.
glm::ivec3 vplInjectionCell(const GridPlacement& placement, const Vpl& vpl, float normalOffsetCells = 0.5f);

// Adds the VPL's intensity lobe flux / pi * clampedCosine(normal) to its injection cell.
// Returns false (and changes nothing) when that cell is outside the grid.
bool injectVpl(ShGrid& grid, const Vpl& vpl, float normalOffsetCells = 0.5f);

// Adds a surfel's blocking potential B(w) = min(1, k |n.w|), k = surfel area / cell area, to the
// geometry cell containing it: gpu::lpvSurfelBlocking, oriented or not as the grid says. Returns
// false (and changes nothing) when that cell is outside the geometry grid.
bool injectSurfel(GeometryGrid& geometry, const Surfel& surfel);

// Applies gpu::lpvClampBlocking (mean blocking at most 1) to every cell; call once after all
// surfels are injected. Occlusion is B clamped to [0, 1] in the direction it is evaluated.
void clampBlocking(GeometryGrid& geometry);

// Trilinear sample of the geometry volume at continuous light-cell coordinates u (zero outside).
gpu::LpvBlocking sampleGeometry(const GeometryGrid& geometry, glm::vec3 lightCellCoords);

// Trilinear sample of the reflectance at continuous light-cell coordinates u (zero outside).
glm::vec3 sampleReflectance(const GeometryGrid& geometry, glm::vec3 lightCellCoords);

// reflectance = albedo * mean blocking (lpvBlockingMean), cell by cell (after clampBlocking).
void setReflectanceFromAlbedo(GeometryGrid& geometry, const std::vector<glm::vec3>& albedo);

// ---- propagation

struct StepResult {
    ShGrid output;
    glm::dvec3 fluxLeft{0.0};      // flux the step sent into cells outside the grid
    glm::dvec3 fluxAbsorbed{0.0};  // flux removed by occlusion (inside and at the border)
};

// One gather step. geometry == nullptr: no occlusion. Per face the transferred flux is
// omega_f * I_src(w_f) * (1 - occlusion), linear (negative values are kept, see the .cpp).
// bounces: the blocked flux times the face's albedo (its reflectance over its mean blocking) goes
// back into the source cell as a clamped-cosine lobe facing against the propagation direction (the
// blocker faces the light); only (1 - albedo) of it is absorbed.
// kernel: gpu::LPV_PROPAGATION_CLASSIC or gpu::LPV_PROPAGATION_DIRECTIONAL (lpv_constants.h).
// bounceBins: with self-exclusion, the LPV_NORMAL_BINS output grids the bounced light goes to,
// each lobe into the bin of the direction it faces (gpu::lpvNormalBin), instead of into
// result.output.
StepResult propagateStep(const ShGrid& input, const GeometryGrid* geometry, bool bounces = false,
                         int kernel = kDefaultPropagation, std::vector<ShGrid>* bounceBins = nullptr);

// sum += add, cell by cell.
void accumulate(ShGrid& sum, const ShGrid& add);

// Runs `steps` steps from the injected grid and returns injected + all step outputs. Step k
// (1-based) uses the geometry only when k >= occlusionFromStep (2 skips the first step, where the
// injected light still sits on its own surface).
ShGrid propagate(const ShGrid& injected, const GeometryGrid* geometry, int steps, int occlusionFromStep = 2,
                 bool bounces = false, int kernel = kDefaultPropagation);

// ---- self-exclusion (lpv.self_exclusion; lpv_constants.h): one grid per VPL normal bin

// LPV_NORMAL_BINS empty grids.
std::vector<ShGrid> makeNormalBins(const GridPlacement& placement);

// injectVpl into the grid of the VPL's normal bin.
bool injectVplBinned(std::vector<ShGrid>& bins, const Vpl& vpl, float normalOffsetCells = 0.5f);

// propagate() for every bin through the same geometry; bounced light moves to the bin it faces.
// Returns each bin's accumulation (injected + all steps); their sum is what propagate() would give
// for all VPLs in one grid.
std::vector<ShGrid> propagateBins(const std::vector<ShGrid>& injected, const GeometryGrid* geometry, int steps,
                                  int occlusionFromStep = 2, bool bounces = false, int kernel = kDefaultPropagation);

// The sum of the bins, cell by cell (the GPU's accumulation slot 0).
ShGrid sumBins(const std::vector<ShGrid>& bins);

// irradianceAt of the sum of all bins but the one of `normal`.
glm::vec3 irradianceExcludingOwnBin(const std::vector<ShGrid>& accumulatedBins, glm::vec3 world, glm::vec3 normal);

// ---- measurement and lookup

// Sum over cells of sqrt(4 pi) * c00, per channel.
glm::dvec3 totalFlux(const ShGrid& grid);

// Trilinear sample of one channel at a world point. Sample positions are clamped to the outermost
// cell centres (like a clamp-to-edge sampler), so points near or beyond the border read the edge.
glm::vec4 sampleTrilinear(const ShGrid& grid, int channel, glm::vec3 world);

// Irradiance (W/m^2 per channel) at a world point for a unit surface normal:
// E(n) = (1 / s^2) * integral I(w) max(0, -n.w) of the trilinearly sampled intensity.
glm::vec3 irradianceAt(const ShGrid& grid, glm::vec3 world, glm::vec3 normal);

}  // namespace lpv
