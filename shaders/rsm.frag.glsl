#version 460
#extension GL_GOOGLE_include_directive : require
#define FRAGMENT_SHADER
// Reflective shadow map (Dachsbacher and Stamminger 2005; docs/LPV.md): per texel of a spot or directional light's view,
// the lit surface's world position (w: the world area the texel covers, 0 = empty texel), normal,
// reflected flux and diffuse albedo. The flux is what the texel reflects, without a second N.L
// (the projected footprint already holds it):
//   directional: Phi = albedo * E_perp * A_texel           (A_texel = orthographic texel area)
//   spot:        Phi = albedo * I * falloff * omega_texel  (omega_texel = the texel's solid angle)
#include "include/scene_bindings.glsl"
#include "include/material.glsl"
#include "include/light_falloff.glsl"
#include "lpv_types.h"

layout(set = 2, binding = 0, std430) readonly buffer Lights { LightParams lights[]; };
layout(set = 2, binding = 1, std430) readonly buffer RsmLayers { RsmLayerParams rsmLayers[]; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) flat in MaterialParams material;  // geometry.vert

layout(location = 0) out vec4 outPositionArea;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outFlux;
layout(location = 3) out vec4 outAlbedo;

// Surfels seen at grazing angles would get an unbounded area; the blocking saturates long before.
const float MIN_SURFEL_COSINE = 0.2;

void main() {
    vec4 baseColor = baseColorOrDiscard(material, inUv);
    RsmLayerParams layer = rsmLayers[draw.passIndex];
    LightParams light = lights[layer.lightIndex];
    vec3 normal = shadingNormal(material, inNormal, inTangent, inUv, gl_FrontFacing);
    vec3 albedo = diffuseAlbedo(material, baseColor.rgb);

    vec3 radiometric;  // E_perp * A_texel, or I * falloff * omega_texel
    vec3 toLight;
    float texelArea;   // world area of the texel's footprint perpendicular to the light
    if (uint(light.directionType.w) == LIGHT_DIRECTIONAL) {
        toLight = -light.directionType.xyz;
        radiometric = light.colorIntensity.rgb * layer.texelMeasure;
        texelArea = layer.texelMeasure;
    } else {
        // From the RSM's (snapped) eye, not the exact light position: the VPL set must not
        // change while the snapped eye stays put.
        vec3 d = inWorldPosition - loadCameraPosition(draw.viewIndex);
        float distanceSquared = max(dot(d, d), 1e-8);
        vec3 fromLight = d * inversesqrt(distanceSquared);
        toLight = -fromLight;
        // Solid angle of this texel: (2 tan(fov/2) / res)^2 on the unit image plane, seen at
        // distance |v| and angle acos(1 / |v|) from the axis: dA cos / r^2 = dA / |v|^3.
        vec2 ndc = gl_FragCoord.xy / float(layer.resolution) * 2.0 - 1.0;
        float tanHalf = layer.texelMeasure;
        float planeLength = length(vec3(ndc * tanHalf, 1.0));
        float texelPlane = 2.0 * tanHalf / float(layer.resolution);
        float omega = texelPlane * texelPlane / (planeLength * planeLength * planeLength);
        radiometric = light.colorIntensity.rgb * spotCone(light, fromLight) * rangeWindow(light, distanceSquared) * omega;
        texelArea = omega * distanceSquared;
    }
    // The VPL faces the light: a double-sided surface lit from behind reflects on that side.
    if (dot(normal, toLight) < 0.0) normal = -normal;
    float surfelArea = texelArea / max(dot(normal, toLight), MIN_SURFEL_COSINE);
    outPositionArea = vec4(inWorldPosition, surfelArea);
    outNormal = vec4(normal, 0.0);
    outFlux = vec4(albedo * radiometric, 0.0);
    outAlbedo = vec4(albedo, 1.0);
}
