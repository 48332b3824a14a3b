#!/usr/bin/env python3
"""Writes the small HDR sky used for SH ambient light: scenes/environments/sky.exr.

A 128x64 lat-long (equirectangular) map, float32 RGB, ZIP compression, deterministic. The
mapping is the renderer's (src/lpv/sh_environment.h): texel (x, y) looks along
    theta = pi (y + 0.5) / H from +Y,   phi = 2 pi (x + 0.5) / W from +Z towards +X,
    direction = (sin theta sin phi, cos theta, sin theta cos phi),
so row 0 is the zenith and the image centre looks down -Z.

Content, linear radiance in W/(m^2 sr):
- sky above the horizon: a gradient from a pale horizon (0.9, 0.95, 1.0) to a blue zenith
  (0.25, 0.45, 0.9), smoothstep in elevation;
- ground below the horizon: a dim brown (0.12, 0.10, 0.08), so that the map is not symmetric
  about the horizon and the SH ambient light has an up/down gradient;
- a sun disc of angular radius SUN_RADIUS_DEG and radiance SUN_RADIANCE at SUN_ELEVATION_DEG
  above the horizon and SUN_AZIMUTH_DEG from +Z towards +X, with the texels on its rim weighted by
  the fraction of 4x4 sub-samples inside the disc (so its solid angle is close to the exact one).

Run from anywhere: .venv/bin/python scripts/gen_environment.py
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep scripts/ free of __pycache__

import numpy as np  # noqa: E402
import OpenEXR  # noqa: E402

WIDTH, HEIGHT = 128, 64
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "environments", "sky.exr")

HORIZON = np.array([0.9, 0.95, 1.0])
ZENITH = np.array([0.25, 0.45, 0.9])
GROUND = np.array([0.12, 0.10, 0.08])
SUN_RADIANCE = np.array([120.0, 110.0, 95.0])
SUN_RADIUS_DEG = 4.0  # larger than the real sun so that a 2.8-degree texel grid resolves it
SUN_ELEVATION_DEG = 55.0
SUN_AZIMUTH_DEG = 30.0
SUBSAMPLES = 4


def direction(u, v):
    """Unit direction of the lat-long point (u, v) in [0, 1]^2 (arrays)."""
    theta = math.pi * v
    phi = 2.0 * math.pi * u
    return np.stack([np.sin(theta) * np.sin(phi), np.cos(theta), np.sin(theta) * np.cos(phi)], axis=-1)


def smoothstep(edge0, edge1, x):
    t = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def sky_radiance():
    ys, xs = np.mgrid[0:HEIGHT, 0:WIDTH].astype(np.float64)
    d = direction((xs + 0.5) / WIDTH, (ys + 0.5) / HEIGHT)
    up = d[..., 1:2]
    t = smoothstep(0.0, 1.0, np.clip(up, 0.0, 1.0))
    sky = HORIZON * (1.0 - t) + ZENITH * t
    image = np.where(up >= 0.0, sky, GROUND)

    elevation = math.radians(SUN_ELEVATION_DEG)
    azimuth = math.radians(SUN_AZIMUTH_DEG)
    sun = np.array([math.cos(elevation) * math.sin(azimuth), math.sin(elevation),
                    math.cos(elevation) * math.cos(azimuth)])
    cos_radius = math.cos(math.radians(SUN_RADIUS_DEG))
    coverage = np.zeros((HEIGHT, WIDTH))
    for sy in range(SUBSAMPLES):
        for sx in range(SUBSAMPLES):
            ds = direction((xs + (sx + 0.5) / SUBSAMPLES) / WIDTH, (ys + (sy + 0.5) / SUBSAMPLES) / HEIGHT)
            coverage += (ds @ sun >= cos_radius)
    coverage = (coverage / SUBSAMPLES ** 2)[..., None]
    return (image * (1.0 - coverage) + SUN_RADIANCE * coverage).astype(np.float32)


def main():
    image = sky_radiance()
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    channels = {name: np.ascontiguousarray(image[:, :, i]) for i, name in enumerate("RGB")}
    with OpenEXR.File(header, channels) as exr_file:
        exr_file.write(os.path.normpath(OUT))
    print(f"wrote {os.path.normpath(OUT)} ({WIDTH}x{HEIGHT}, max {image.max():.1f})")


if __name__ == "__main__":
    main()
