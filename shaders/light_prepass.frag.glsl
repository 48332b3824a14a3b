#version 460
#extension GL_GOOGLE_include_directive : require
// Light pre-pass (deferred lighting): one full-screen draw per light, scissored to the light's
// screen bounds, adding this light's contribution to two HDR buffers:
//   diffuse  += E / pi               (times albedo in compose = Lambertian radiance)
//   specular += E * (n + 8)/(8 pi) * (N.H)^n   (normalised Blinn-Phong, times specular colour in compose)
// E is the radiometric irradiance of docs/CONVENTIONS.md: I cos / d^2 for spot and point
// lights (cd read as W/sr), lux * cos for directional lights (read as W/m^2), times the shadow term.
#include "gpu_types.h"
#include "include/light_falloff.glsl"

// The camera as a uniform block and the light as flat inputs (light_prepass.vert), not storage
// buffers: lavapipe loads a uniform once for all the lanes of a fragment batch, where a
// storage-buffer load loops over the lanes (docs/BENCHMARKS.md).
layout(set = 0, binding = 0, std140) uniform CameraView { ViewUniforms camera; };
layout(set = 0, binding = 1) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 2) uniform sampler2D gbufferNormalSpecPower;
layout(set = 0, binding = 3) uniform sampler2DArrayShadow shadowMaps;
layout(set = 0, binding = 4) uniform samplerCubeArrayShadow pointShadowMaps;

layout(location = 0) flat in LightParams light;

layout(location = 0) out vec4 outDiffuse;
layout(location = 1) out vec4 outSpecular;

const float PI = 3.14159265358979;

// Percentage-closer filtering over (2r+1)^2 taps of a spot/directional shadow map.
float shadowFactor2D(LightParams light, vec3 worldPosition, vec3 normal, uint type) {
    // Normal offset of a fixed number of shadow texels; perspective texels grow with distance.
    float texelScale = type == LIGHT_DIRECTIONAL ? 1.0 : distance(worldPosition, light.positionRange.xyz);
    vec3 offsetPosition = worldPosition + normal * light.shadowParams.x * texelScale;
    vec4 clip = light.shadowClipFromWorld * vec4(offsetPosition, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    if (clip.w <= 0.0 || ndc.z > 1.0) return 1.0;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    float depth = ndc.z - light.spotShadow.w;
    float layer = light.spotShadow.z;
    int radius = int(light.shadowParams.y);
    float texel = 1.0 / float(textureSize(shadowMaps, 0).x);
    float lit = 0.0;
    for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x)
            lit += texture(shadowMaps, vec4(uv + vec2(x, y) * texel, layer, depth));
    return lit / float((2 * radius + 1) * (2 * radius + 1));
}

// Point lights: one cube map per light holding perspective depth of each 90-degree face.
float shadowFactorCube(LightParams light, vec3 worldPosition, vec3 normal) {
    float texelScale = distance(worldPosition, light.positionRange.xyz);
    vec3 toSurface = worldPosition + normal * light.shadowParams.x * texelScale - light.positionRange.xyz;
    vec3 a = abs(toSurface);
    float majorDistance = max(a.x, max(a.y, a.z));
    float n = light.shadowParams.z, f = light.shadowParams.w;
    float depth = f / (f - n) * (1.0 - n / majorDistance) - light.spotShadow.w;
    return texture(pointShadowMaps, vec4(toSurface, light.spotShadow.z), depth);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(gbufferDepth, pixel, 0).r;
    if (depth >= 1.0) discard;  // background
    ViewUniforms view = camera;
    vec2 ndcXy = (vec2(pixel) + 0.5) * view.viewport.zw * 2.0 - 1.0;
    vec4 world = view.worldFromClip * vec4(ndcXy, depth, 1.0);
    vec3 position = world.xyz / world.w;
    vec4 normalSpec = texelFetch(gbufferNormalSpecPower, pixel, 0);
    vec3 normal = normalize(normalSpec.xyz);

    uint type = uint(light.directionType.w);
    vec3 toLight;
    float attenuation = 1.0;
    if (type == LIGHT_DIRECTIONAL) {
        toLight = -light.directionType.xyz;
    } else {
        vec3 d = light.positionRange.xyz - position;
        float distanceSquared = max(dot(d, d), 1e-8);
        toLight = d * inversesqrt(distanceSquared);
        attenuation = rangeWindow(light, distanceSquared) / distanceSquared;
        if (type == LIGHT_SPOT) attenuation *= spotCone(light, -toLight);
    }
    float nDotL = dot(normal, toLight);
    if (nDotL <= 0.0 || attenuation <= 0.0) discard;
    float shadow = type == LIGHT_POINT ? shadowFactorCube(light, position, normal)
                                       : shadowFactor2D(light, position, normal, type);
    vec3 irradiance = light.colorIntensity.rgb * attenuation * nDotL * shadow;

    vec3 toEye = normalize(view.cameraPosition.xyz - position);
    vec3 halfVector = normalize(toLight + toEye);
    float power = normalSpec.w;
    float lobe = (power + 8.0) / (8.0 * PI) * pow(max(dot(normal, halfVector), 0.0), power);
    outDiffuse = vec4(irradiance / PI, 0.0);
    outSpecular = vec4(irradiance * lobe, 0.0);
}
