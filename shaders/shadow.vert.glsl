#version 460
#extension GL_GOOGLE_include_directive : require
// Shadow-map depth from one light view; UVs are passed on for alpha-masked materials.
#include "include/scene_bindings.glsl"

layout(location = 0) out vec2 outUv;

void main() {
    Vertex vertex = loadVertex(gl_VertexIndex);
    vec4 world = loadWorldFromObject(draw.transformIndex) * vec4(vertex.position, 1.0);
    outUv = vec2(vertex.u, vertex.v);
    gl_Position = loadClipFromWorld(draw.viewIndex) * world;
}
