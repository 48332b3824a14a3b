// Defaults for scenes that lack a camera or lights (most downloaded models have neither).
//
// Camera (added when Scene::cameras is empty): it looks at the centre c of Scene::bounds from
// the direction d = (0, sin 20deg, cos 20deg), i.e. from in front (+Z) and slightly above,
// with +Y up. Its vertical field of view is Config::fitFovDeg; its aspect ratio is
// imageAspect. The bounding sphere of the box (centre c, radius r = half the diagonal) is
// fitted into the narrower of the vertical and horizontal field of view: the eye sits at
// c + d * 1.05 r / sin(half the narrower angle), so every corner of the bounds is in view.
// znear = max(distance - r, 0) / 2 (at least r / 1000) and zfar = 2 (distance + r).
//
// Light (added when Scene::lights is empty): a directional sun with Config::sunIlluminance
// (lux, read as W/m^2) and Config::sunColor. The sun stands Config::sunElevationDeg above the
// horizon, at azimuth Config::sunAzimuthDeg measured from +Z towards +X; the light's direction
// points from the sun to the scene: -(cos(el) sin(az), sin(el), cos(el) cos(az)).
//
// Each addition prints one warning line ("warning: <file>: ...") and is recorded in
// Scene::warnings.
#pragma once

#include "config/config.h"
#include "scene/scene.h"

namespace lpv {

void addDefaultCameraAndLights(Scene& scene, const Config& config, float imageAspect);

// The default sun for the config's sun.* keys (what addDefaultCameraAndLights adds; the
// interactive app replaces it when those keys change).
Light defaultSun(const Scene& scene, const Config& config);

}  // namespace lpv
