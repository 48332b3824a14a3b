#version 460
#extension GL_GOOGLE_include_directive : require
#define FRAGMENT_SHADER
// G-buffer: world normal + specular power, diffuse albedo (alpha: what the pixel is, the
// GBUFFER_* values of gpu_types.h), specular colour + roughness. Depth comes from the depth
// attachment. The material is evaluated here only: compose reads it back (full screen).
#include "include/scene_bindings.glsl"
#include "include/material.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) flat in MaterialParams material;  // geometry.vert

layout(location = 0) out vec4 outNormalSpecPower;
layout(location = 1) out vec4 outAlbedo;
layout(location = 2) out vec4 outSpecularRoughness;

void main() {
    vec4 baseColor = baseColorOrDiscard(material, inUv);
    bool pointOrLine = draw.passIndex == DRAW_PASS_POINTS_AND_LINES;
    bool unlit = pointOrLine && dot(inNormal, inNormal) == 0.0;
    // An unlit point or line (no normal) faces the camera, so that the passes reading the
    // G-buffer see a finite normal; compose shows its base colour and ignores its light.
    vec3 normal = unlit ? normalize(loadCameraPosition(draw.viewIndex) - inWorldPosition)
                        : shadingNormal(material, inNormal, inTangent, inUv, gl_FrontFacing);
    outNormalSpecPower = vec4(normal, specularPower(material.roughness));
    if (unlit) {
        outAlbedo = vec4(baseColor.rgb, GBUFFER_UNLIT);
        outSpecularRoughness = vec4(0.0);
        return;
    }
    outAlbedo = vec4(diffuseAlbedo(material, baseColor.rgb), pointOrLine ? GBUFFER_POINT_OR_LINE : GBUFFER_SURFACE);
    outSpecularRoughness = vec4(specularColor(material, baseColor.rgb), clamp(material.roughness, 0.0, 1.0));
}
