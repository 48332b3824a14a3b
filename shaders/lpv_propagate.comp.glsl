#version 460
#extension GL_GOOGLE_include_directive : require
// One LPV propagation step (gather form, Kaplanyan and Dachsbacher 2010; docs/LPV.md), the CPU reference's propagateStep
// (src/lpv/lpv_reference.cpp) per receiving cell: from each of the 6 axial neighbours, through
// each of the 5 faces of the receiving cell that do not touch it,
//   Phi_f = omega_f * I_src(w_f) * (1 - occlusion_f),  re-emitted with the kernel's lobe
// (params.propagation: classic Phi_f / pi * clampedCos(n_f), directional Phi_f * Y(w_f)),
// I_src not clamped (the kernel is linear). occlusion_f is the geometry volume's blocking tensor
// (lpv_blocking.h) at the centre of the face shared with the neighbour, evaluated towards w_f,
// clamped to [0, 1]; off on the first step.
// The output goes to the next ping-pong buffer and is added to the accumulation.
// With self-exclusion (params.bins = LPV_NORMAL_BINS, lpv_constants.h) each bin propagates on its
// own through the same geometry, is accumulated into its own slot and into the total (slot 0);
// bounced light goes to the bin of the direction it is re-emitted facing.
// With multiple bounces (params.applyBounces), the light this cell sends towards each neighbour
// that the shared face blocks comes back, times the face's albedo, as a clamped-cosine lobe facing
// against the propagation direction: the reference's bounce term, seen from the source cell.
#include "sh.h"
#include "lpv_blocking.h"
#include "lpv_constants.h"
#include "lpv_types.h"

// x runs along the SIMD lanes (lavapipe runs 8 invocations at once): neighbouring lanes read
// neighbouring cells.
layout(local_size_x = 8, local_size_y = 4, local_size_z = 2) in;

// Volumes are buffers of vec4, [cell][channel] for SH (lpv_volume.h).
// [bin][cell][channel]; the accumulation [slot][cell][channel], slot 0 the sum of the bins.
// The inputs are read as uniform texel buffers: lavapipe fetches texels for all SIMD lanes at
// once, where a storage-buffer load is a loop over the lanes (docs/BENCHMARKS.md).
layout(set = 0, binding = 0) uniform samplerBuffer source;  // this step's input
layout(set = 0, binding = 1, std430) writeonly buffer Destination { vec4 destination[]; };
layout(set = 0, binding = 2, std430) writeonly buffer Accumulated { vec4 accumulated[]; };
layout(set = 0, binding = 5) uniform samplerBuffer accumulatedIn;  // the same buffer, read
layout(set = 0, binding = 3) uniform samplerBuffer geometry;     // [cell] LpvBlocking: diagonal, offDiagonal
layout(set = 0, binding = 4) uniform samplerBuffer reflectance;  // rgb: albedo * mean blocking

layout(push_constant) uniform Push { LpvPropagateParams params; };

int linearIndex(ivec3 cell) { return cell.x + params.gridSize * (cell.y + params.gridSize * cell.z); }

bool insideGrid(ivec3 cell) {
    return all(greaterThanEqual(cell, ivec3(0))) && all(lessThan(cell, ivec3(params.gridSize)));
}

// Per neighbour the 5 face transfers are written out by hand, using that every face normal and
// every propagation direction is an axis (the tables in lpv_constants.h, term by term):
//   far face:  w = sign e_a,                      n = sign e_a,
//   side face: w = A sign e_a + L side e_j (j != a, side = +-1),  n = side e_j,
// so I(w) = Y00 c00 + Y1 (b . w) needs two band-1 components, and the re-emitted lobe adds to
// band 0, to the axis' band-1 component and to the side's (lpvReemitCoefficients). Occlusion is
// per face (oriented blocking differs between the far and the side faces), so the 5 terms do not
// collapse into one per neighbour.
// The bounce lobe is always clampedCos(n) / pi (the blocker reflects diffusely): the classic
// kernel's far-face coefficients.

// Band-1 coefficients as an xyz vector (sh.h stores them in the order y, z, x).
vec3 band1(vec4 sh) { return vec3(sh.w, sh.y, sh.z); }

// The flux an intensity sends through the 5 faces of the neighbour in direction sign * e_axis,
// unoccluded: the far face, then the side faces +sideA, -sideA, +sideB, -sideB (the table order).
struct FaceFluxes {
    float far;
    vec4 sides;
};

FaceFluxes faceFluxes(int axis, float sign, vec4 intensity) {
    int sideA = axis == 0 ? 1 : 0;
    int sideB = axis == 2 ? 1 : 2;
    vec3 i1 = band1(intensity);
    float mean = SH_Y00 * intensity.x;
    float axial = SH_Y1 * sign * i1[axis];
    float lateralA = SH_Y1 * LPV_SIDE_LATERAL * i1[sideA];
    float lateralB = SH_Y1 * LPV_SIDE_LATERAL * i1[sideB];
    float sideAxial = mean + LPV_SIDE_AXIAL * axial;
    FaceFluxes f;
    f.far = LPV_FAR_FACE_SOLID_ANGLE * (mean + axial);
    f.sides = LPV_SIDE_FACE_SOLID_ANGLE *
              vec4(sideAxial + lateralA, sideAxial - lateralA, sideAxial + lateralB, sideAxial - lateralB);
    return f;
}

// Occlusion of the 5 faces for light travelling along LPV_DIRECTIONS[d] through a face whose
// blocking is `blocking`: B at each face's evaluation direction, clamped to [0, 1].
FaceFluxes faceOcclusion(int d, LpvBlocking blocking) {
    FaceFluxes o;
    o.far = clamp(lpvBlockingAt(blocking, LPV_FACE_EVAL_DIRECTIONS[d * 5]), 0.0, 1.0);
    for (int f = 0; f < 4; ++f) o.sides[f] = clamp(lpvBlockingAt(blocking, LPV_FACE_EVAL_DIRECTIONS[d * 5 + 1 + f]), 0.0, 1.0);
    return o;
}

// Light from the neighbour at cell - sign * e_axis into this cell. intensity: the neighbour's
// three channels; transmittance: 1 - occlusion per face (1 without occlusion).
void gatherFromNeighbour(int axis, float sign, vec4 intensity[3], FaceFluxes transmittance, vec4 reemit,
                         inout float out0[3], inout vec3 out1[3]) {
    int sideA = axis == 0 ? 1 : 0;
    int sideB = axis == 2 ? 1 : 2;
    for (int c = 0; c < 3; ++c) {
        FaceFluxes flux = faceFluxes(axis, sign, intensity[c]);
        // Flux through each face, then re-emitted from this cell's centre.
        float farFlux = transmittance.far * flux.far;
        vec4 sideFlux = transmittance.sides * flux.sides;
        float sideSum = sideFlux.x + sideFlux.y + sideFlux.z + sideFlux.w;
        out0[c] += reemit.x * (farFlux + sideSum);
        out1[c][axis] += sign * (reemit.y * farFlux + reemit.z * sideSum);
        out1[c][sideA] += reemit.w * (sideFlux.x - sideFlux.y);
        out1[c][sideB] += reemit.w * (sideFlux.z - sideFlux.w);
    }
}

void main() {
    ivec3 cell = ivec3(gl_GlobalInvocationID);
    if (!insideGrid(cell)) return;
    bool occlusion = params.applyOcclusion != 0u;
    bool bounces = occlusion && params.applyBounces != 0u;

    // The reference samples the geometry trilinearly at the centre of the face shared with each
    // neighbour. Geometry cell g is centred at light-cell coordinate g + 1, so that face centre
    // lies on the geometry cells' plane along the neighbour's axis and half way between them on
    // the other two: the mean of 4 geometry cells, all among the 8 at cell - 1 .. cell. Fetch
    // those 8 once.
    LpvBlocking corner[8];
    vec3 cornerReflectance[8];
    for (int i = 0; i < 8; ++i) {
        ivec3 offset = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        ivec3 g = cell - 1 + offset;
        bool present = occlusion && insideGrid(g);
        corner[i] = lpvBlockingZero();
        if (present) {
            corner[i].diagonal = texelFetch(geometry, 2 * linearIndex(g));
            corner[i].offDiagonal = texelFetch(geometry, 2 * linearIndex(g) + 1);
        }
        cornerReflectance[i] = present && bounces ? texelFetch(reflectance, linearIndex(g)).rgb : vec3(0.0);
    }

    // Per face shared with a neighbour, the same for every bin: the transmittance of the light
    // arriving from that neighbour, the occlusion of the light this cell sends to it (bounces),
    // and the face's albedo (its reflectance over its mean blocking).
    FaceFluxes transmittance[LPV_DIRECTION_COUNT];
    FaceFluxes returned[LPV_DIRECTION_COUNT];
    vec3 faceAlbedo[LPV_DIRECTION_COUNT];
    for (int d = 0; d < LPV_DIRECTION_COUNT; ++d) {
        int axis = d / 2;
        // The face towards the neighbour: corners on the neighbour's side of this cell's min corner.
        int sideBit = (d & 1) << axis;  // 0 for a +direction (geometry index cell - 1), else 1
        LpvBlocking face = lpvBlockingZero();
        vec3 faceReflectance = vec3(0.0);
        for (int i = 0; i < 8; ++i) {
            if ((i & (1 << axis)) == sideBit) {
                face = lpvBlockingAdd(face, corner[i]);
                faceReflectance += cornerReflectance[i];
            }
        }
        face = lpvBlockingScale(face, 0.25);
        FaceFluxes blocked = faceOcclusion(d, face);
        transmittance[d].far = 1.0 - blocked.far;
        transmittance[d].sides = 1.0 - blocked.sides;
        returned[d].far = 0.0;
        returned[d].sides = vec4(0.0);
        faceAlbedo[d] = vec3(0.0);
        if (bounces) {  // only the bounce term reads these
            returned[d] = faceOcclusion(d ^ 1, face);  // LPV_DIRECTIONS alternates +axis, -axis
            float meanBlocking = lpvBlockingMean(face);
            if (meanBlocking > 0.0) faceAlbedo[d] = 0.25 * faceReflectance / meanBlocking;
        }
    }

    vec4 reemit = lpvReemitCoefficients(int(params.propagation));
    vec4 bounceLobe = lpvReemitCoefficients(LPV_PROPAGATION_CLASSIC);
    const int bins = int(params.bins);
    const int cellCount = params.gridSize * params.gridSize * params.gridSize;
    const int here = linearIndex(cell);
    // What this cell holds, all bins together: the bounce term is linear in it.
    vec4 own[3] = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
    if (bounces) {
        for (int bin = 0; bin < bins; ++bin)
            for (int c = 0; c < 3; ++c) own[c] += texelFetch(source, (bin * cellCount + here) * 3 + c);
    }
    vec4 total[3] = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
    for (int bin = 0; bin < bins; ++bin) {
        float out0[3] = float[3](0.0, 0.0, 0.0);
        vec3 out1[3] = vec3[3](vec3(0.0), vec3(0.0), vec3(0.0));
        for (int d = 0; d < LPV_DIRECTION_COUNT; ++d) {
            ivec3 neighbour = cell - LPV_DIRECTIONS[d];
            int axis = d / 2;
            float sign = (d & 1) == 0 ? 1.0 : -1.0;  // LPV_DIRECTIONS alternates +axis, -axis
            // Light this cell sends towards that neighbour (direction -sign e_axis) and the face
            // reflects comes back facing +sign e_axis = LPV_DIRECTIONS[d]: with bins, into bin d.
            // The neighbour may lie outside the grid.
            if (bounces && (bins == 1 || bin == d)) {
                for (int c = 0; c < 3; ++c) {
                    FaceFluxes sent = faceFluxes(axis, -sign, own[c]);
                    float blocked = returned[d].far * sent.far + dot(returned[d].sides, sent.sides);
                    float reflected = faceAlbedo[d][c] * blocked;
                    out0[c] += bounceLobe.x * reflected;
                    out1[c][axis] += bounceLobe.y * sign * reflected;
                }
            }
            if (!insideGrid(neighbour)) continue;  // cells outside the grid are empty
            vec4 intensity[3];
            for (int c = 0; c < 3; ++c) intensity[c] = texelFetch(source, (bin * cellCount + linearIndex(neighbour)) * 3 + c);
            gatherFromNeighbour(axis, sign, intensity, transmittance[d], reemit, out0, out1);
        }
        for (int c = 0; c < 3; ++c) {
            vec4 gathered = vec4(out0[c], out1[c].y, out1[c].z, out1[c].x);
            destination[(bin * cellCount + here) * 3 + c] = gathered;
            if (bins > 1) {
                int slot = ((1 + bin) * cellCount + here) * 3 + c;
                accumulated[slot] = texelFetch(accumulatedIn, slot) + gathered;
            }
            total[c] += gathered;
        }
    }
    for (int c = 0; c < 3; ++c) accumulated[here * 3 + c] = texelFetch(accumulatedIn, here * 3 + c) + total[c];
}
