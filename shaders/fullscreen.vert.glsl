#version 460
#extension GL_GOOGLE_include_directive : require
// One triangle that covers the viewport; the scissor rectangle bounds the work per light.
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
