// Distance and cone falloff of punctual lights (KHR_lights_punctual; docs/CONVENTIONS.md), shared by the light
// pre-pass (direct light) and the RSM (the light the VPLs reflect), so both see the same light.
#ifndef LIGHT_FALLOFF_GLSL
#define LIGHT_FALLOFF_GLSL

#include "gpu_types.h"

// glTF's recommended smooth window to zero at the range (1 when the light is unbounded).
float rangeWindow(LightParams light, float distanceSquared) {
    float range = light.positionRange.w;
    if (range <= 0.0) return 1.0;
    float ratio = distanceSquared / (range * range);
    float window = clamp(1.0 - ratio * ratio, 0.0, 1.0);
    return window * window;
}

// KHR_lights_punctual spot cone: t = clamp((cos a - cos outer) / (cos inner - cos outer)), t^2.
// fromLight: unit direction from the light to the point.
float spotCone(LightParams light, vec3 fromLight) {
    float cosAngle = dot(fromLight, light.directionType.xyz);
    float t = clamp((cosAngle - light.spotShadow.x) * light.spotShadow.y, 0.0, 1.0);
    return t * t;
}

#endif
