// Light propagation constants shared verbatim by the GPU propagation shader and the CPU
// reference (src/lpv/lpv_reference.cpp), written in the common subset of C++ (glm) and GLSL 4.60.
//
// Geometry of one gather (unit cells): a receiving cell at p takes light from its neighbour at
// p - LPV_DIRECTIONS[d], so LPV_DIRECTIONS[d] is the direction the light travels. Seen from the
// neighbour's centre, the receiving cell shows 5 faces that do not touch the neighbour:
//   face 0, the far face: centre at distance 1.5 along the direction, solid angle 0.4006696846 sr;
//   faces 1..4, the side faces: centre at 1 along the direction plus 0.5 along a perpendicular
//   axis, solid angle 0.4234313544 sr each. Far + 4 sides = 2 pi / 3 (the near face's solid angle
//   from the neighbour's centre; every ray through it leaves through one of the other 5 faces).
// For each direction d and face f (table index d * 5 + f):
//   LPV_FACE_EVAL_DIRECTIONS: unit direction from the neighbour's centre to the face centre, where
//                             the neighbour's intensity is evaluated;
//   LPV_FACE_NORMALS:         outward normal of that face of the receiving cell, the axis of the
//                             clamped-cosine lobe the received flux is re-emitted with.
// Side faces are listed in the order of LPV_DIRECTIONS, skipping the two along the direction.
#ifndef LPV_CONSTANTS_H
#define LPV_CONSTANTS_H

#include "gpu_types.h"

#ifdef __cplusplus
namespace gpu {
#endif

const float LPV_FAR_FACE_SOLID_ANGLE = 0.4006696846f;   // 4 asin(1/10)
const float LPV_SIDE_FACE_SOLID_ANGLE = 0.4234313544f;  // (2 pi / 3 - far) / 4

const int LPV_DIRECTION_COUNT = 6;
const int LPV_FACES_PER_DIRECTION = 5;

const ivec3 LPV_DIRECTIONS[6] = {
    ivec3(1, 0, 0), ivec3(-1, 0, 0), ivec3(0, 1, 0), ivec3(0, -1, 0), ivec3(0, 0, 1), ivec3(0, 0, -1),
};

// normalize(direction + 0.5 * sideAxis) = A * direction + L * sideAxis.
const float LPV_SIDE_AXIAL = 0.894427191f;   // 1 / sqrt(1.25)
const float LPV_SIDE_LATERAL = 0.4472135955f; // 0.5 / sqrt(1.25)

const vec3 LPV_FACE_EVAL_DIRECTIONS[30] = {
    // +X: far, then sides +Y, -Y, +Z, -Z
    vec3(1.0f, 0.0f, 0.0f),
    vec3(LPV_SIDE_AXIAL, LPV_SIDE_LATERAL, 0.0f), vec3(LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL, 0.0f),
    vec3(LPV_SIDE_AXIAL, 0.0f, LPV_SIDE_LATERAL), vec3(LPV_SIDE_AXIAL, 0.0f, -LPV_SIDE_LATERAL),
    // -X
    vec3(-1.0f, 0.0f, 0.0f),
    vec3(-LPV_SIDE_AXIAL, LPV_SIDE_LATERAL, 0.0f), vec3(-LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL, 0.0f),
    vec3(-LPV_SIDE_AXIAL, 0.0f, LPV_SIDE_LATERAL), vec3(-LPV_SIDE_AXIAL, 0.0f, -LPV_SIDE_LATERAL),
    // +Y: far, then sides +X, -X, +Z, -Z
    vec3(0.0f, 1.0f, 0.0f),
    vec3(LPV_SIDE_LATERAL, LPV_SIDE_AXIAL, 0.0f), vec3(-LPV_SIDE_LATERAL, LPV_SIDE_AXIAL, 0.0f),
    vec3(0.0f, LPV_SIDE_AXIAL, LPV_SIDE_LATERAL), vec3(0.0f, LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL),
    // -Y
    vec3(0.0f, -1.0f, 0.0f),
    vec3(LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL, 0.0f), vec3(-LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL, 0.0f),
    vec3(0.0f, -LPV_SIDE_AXIAL, LPV_SIDE_LATERAL), vec3(0.0f, -LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL),
    // +Z: far, then sides +X, -X, +Y, -Y
    vec3(0.0f, 0.0f, 1.0f),
    vec3(LPV_SIDE_LATERAL, 0.0f, LPV_SIDE_AXIAL), vec3(-LPV_SIDE_LATERAL, 0.0f, LPV_SIDE_AXIAL),
    vec3(0.0f, LPV_SIDE_LATERAL, LPV_SIDE_AXIAL), vec3(0.0f, -LPV_SIDE_LATERAL, LPV_SIDE_AXIAL),
    // -Z
    vec3(0.0f, 0.0f, -1.0f),
    vec3(LPV_SIDE_LATERAL, 0.0f, -LPV_SIDE_AXIAL), vec3(-LPV_SIDE_LATERAL, 0.0f, -LPV_SIDE_AXIAL),
    vec3(0.0f, LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL), vec3(0.0f, -LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL),
};

const vec3 LPV_FACE_NORMALS[30] = {
    // +X
    vec3(1.0f, 0.0f, 0.0f),
    vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // -X
    vec3(-1.0f, 0.0f, 0.0f),
    vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // +Y
    vec3(0.0f, 1.0f, 0.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // -Y
    vec3(0.0f, -1.0f, 0.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // +Z
    vec3(0.0f, 0.0f, 1.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f),
    // -Z
    vec3(0.0f, 0.0f, -1.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f),
};

LPV_INLINE float lpvFaceSolidAngle(int face) {
    return face == 0 ? LPV_FAR_FACE_SOLID_ANGLE : LPV_SIDE_FACE_SOLID_ANGLE;
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
