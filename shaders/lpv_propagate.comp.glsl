#version 460
#extension GL_GOOGLE_include_directive : require
// One LPV propagation step on RGBA32F volumes; the kernel is in include/lpv_propagate.glsl.
#define LPV_SH_FORMAT rgba32f
#include "include/lpv_propagate.glsl"
