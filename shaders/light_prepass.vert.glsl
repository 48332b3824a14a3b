#version 460
#extension GL_GOOGLE_include_directive : require
// The light pre-pass's full-screen triangle (scissored to the light's screen bounds), carrying the
// light's parameters to every fragment as flat varyings: the three vertices read the lights
// buffer, the fragments do not. On lavapipe a storage-buffer load in a fragment shader loops over
// the lanes of its batch, a flat input is one broadcast (docs/BENCHMARKS.md). LightParams is 144
// bytes, over the 128 bytes of push constants every device offers.
#include "gpu_types.h"

layout(set = 0, binding = 5, std430) readonly buffer Lights { LightParams lights[]; };
layout(push_constant) uniform Push { LightPushConstants push; };

layout(location = 0) flat out LightParams light;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
    light = lights[push.lightIndex];
}
