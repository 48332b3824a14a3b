// Workgroup reduction of luminance sums, shared by exposure.comp and exposure_reduce.comp (256
// invocations): every invocation passes its (sum of log(delta + Y), count, min Y, max Y) and gets
// the workgroup's, after a tree of barriers (all invocations must call it).
#ifndef LUMINANCE_REDUCE_GLSL
#define LUMINANCE_REDUCE_GLSL

shared vec4 sharedLuminance[256];

vec4 combineLuminance(vec4 a, vec4 b) {
    return vec4(a.x + b.x, a.y + b.y, min(a.z, b.z), max(a.w, b.w));
}

vec4 reduceLuminance(uint id, vec4 local) {
    sharedLuminance[id] = local;
    barrier();
    for (uint stride = 128u; stride > 0u; stride >>= 1u) {
        if (id < stride) sharedLuminance[id] = combineLuminance(sharedLuminance[id], sharedLuminance[id + stride]);
        barrier();
    }
    return sharedLuminance[0];
}

#endif
