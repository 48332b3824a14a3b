#version 460
#extension GL_GOOGLE_include_directive : require
#define FRAGMENT_SHADER
// G-buffer: world normal + specular power, diffuse albedo (alpha 1 on surfaces, 0 on points and
// lines, which the LPV's G-buffer occlusion skips). Depth comes from the depth attachment.
#include "include/scene_bindings.glsl"
#include "include/material.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) flat in MaterialParams material;  // geometry.vert

layout(location = 0) out vec4 outNormalSpecPower;
layout(location = 1) out vec4 outAlbedo;

void main() {
    vec4 baseColor = baseColorOrDiscard(material, inUv);
    bool pointOrLine = draw.passIndex == DRAW_PASS_POINTS_AND_LINES;
    // An unlit point or line (no normal) faces the camera, so that the passes reading the
    // G-buffer see a finite normal; compose ignores their light.
    vec3 normal = pointOrLine && dot(inNormal, inNormal) == 0.0
                      ? normalize(loadCameraPosition(draw.viewIndex) - inWorldPosition)
                      : shadingNormal(material, inNormal, inTangent, inUv, gl_FrontFacing);
    outNormalSpecPower = vec4(normal, specularPower(material.roughness));
    outAlbedo = vec4(diffuseAlbedo(material, baseColor.rgb), pointOrLine ? 0.0 : 1.0);
}
