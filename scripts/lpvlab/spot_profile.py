"""The glTF spot-light falloff and the Mitsuba projection texture that reproduces it.

glTF (KHR_lights_punctual) attenuates a spot by t^2 with
t = clamp((cos a - cos outer) / (cos inner - cos outer), 0, 1), a = angle to the axis.
Mitsuba's spot instead ramps linearly in angle from beam_width to cutoff_angle, but it
multiplies its intensity by an optional texture looked up at
uv = 0.5 + 0.5 * (x / z, y / z) / tan(cutoff_angle) in the light's local frame (+Z = axis).
So with cutoff_angle = outer, beam_width a hair below it (the linear ramp then only
touches directions where t^2 is already ~0), and a texture holding t^2 at every texel
centre, the emitted intensity is the glTF one up to bilinear interpolation between texels.
"""

import math

import numpy as np

# Mitsuba's uv mapping divides by tan(cutoff); keep the cone strictly inside a hemisphere.
MAX_CUTOFF_RADIANS = math.radians(89.0)
BEAM_WIDTH_GAP_DEGREES = 1e-3
DEFAULT_RESOLUTION = 2048


def gltf_spot_falloff(cos_angle, inner, outer):
    """t^2 of the glTF spot profile for cos(angle to the axis); inner/outer half-angles in radians."""
    cos_angle = np.asarray(cos_angle, dtype=np.float64)
    cos_inner, cos_outer = math.cos(inner), math.cos(outer)
    if cos_inner - cos_outer <= 1e-9:  # no smooth band: a hard-edged cone
        return (cos_angle > cos_outer).astype(np.float64)
    t = np.clip((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0)
    return t * t


def mitsuba_cone_angles(outer):
    """(cutoff_angle, beam_width) in degrees for Mitsuba's spot, from the glTF outer angle."""
    cutoff = math.degrees(min(outer, MAX_CUTOFF_RADIANS))
    return cutoff, max(cutoff - BEAM_WIDTH_GAP_DEGREES, 0.0)


def profile_texture(inner, outer, resolution=DEFAULT_RESOLUTION):
    """(res, res) float32 texture of the glTF falloff, laid out for Mitsuba's uv mapping."""
    cutoff = math.radians(mitsuba_cone_angles(outer)[0])
    uv = (np.arange(resolution, dtype=np.float64) + 0.5) / resolution
    tangent = (2.0 * uv - 1.0) * math.tan(cutoff)  # x/z (or y/z) of the direction through each texel centre
    tx, ty = np.meshgrid(tangent, tangent, indexing="xy")
    cos_angle = 1.0 / np.sqrt(1.0 + tx * tx + ty * ty)
    return gltf_spot_falloff(cos_angle, inner, outer).astype(np.float32)
