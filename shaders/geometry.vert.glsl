#version 460
#extension GL_GOOGLE_include_directive : require
// Shared vertex stage of the G-buffer and compose passes: one module, one code path, so both
// passes produce the same positions and compose can test depth EQUAL against the G-buffer.
#include "include/scene_bindings.glsl"

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outTangent;
// The draw's material, for the fragments: read here once per vertex, not per fragment (on
// lavapipe a storage-buffer load in a fragment shader loops over the lanes; a flat input is one
// broadcast, docs/BENCHMARKS.md).
layout(location = 4) flat out MaterialParams outMaterial;

void main() {
    Vertex vertex = loadVertex(gl_VertexIndex);
    mat4 worldFromObject = loadWorldFromObject(draw.transformIndex);
    vec4 world = worldFromObject * vec4(vertex.position, 1.0);
    outWorldPosition = world.xyz;
    outNormal = mat3(loadNormalFromObject(draw.transformIndex)) * vertex.normal;
    outUv = vec2(vertex.u, vertex.v);
    outTangent = vec4(mat3(worldFromObject) * vertex.tangent.xyz, vertex.tangent.w);
    gl_Position = loadClipFromWorld(draw.viewIndex) * world;
    gl_PointSize = 1.0;  // point-list draws (glTF POINTS): one pixel, as the Khronos sample viewer
    outMaterial = loadMaterial(draw.materialIndex);
}
