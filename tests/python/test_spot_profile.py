"""The Mitsuba spot built from a glTF spot must emit the glTF falloff t^2 (KHR_lights_punctual spot cone; docs/CONVENTIONS.md)."""

import math

import numpy as np
import pytest

from lpvlab.gltf import Light
from lpvlab.spot_profile import profile_texture

mi = pytest.importorskip("mitsuba")


def _max_falloff_error(emitter, position, axis, inner, outer, intensity):
    distance = 2.0
    worst = 0.0
    for angle in np.linspace(0.0, outer + 0.05, 41):
        for azimuth in np.linspace(0.0, 2 * math.pi, 7, endpoint=False):
            perp = np.array([math.cos(azimuth), 0.0, math.sin(azimuth)])
            point = position + distance * (math.cos(angle) * axis + math.sin(angle) * perp)
            it = mi.Interaction3f()
            it.p = mi.ScalarPoint3f(*point)
            _, value = emitter.sample_direction(it, mi.Point2f(0.5, 0.5))
            falloff = float(value[0]) * distance**2 / intensity
            worst = max(worst, abs(falloff - _gltf_t_squared(angle, inner, outer)))
    return worst


def _gltf_t_squared(angle, inner, outer):
    # Written out here rather than imported, so the test does not reuse the code under test.
    t = (math.cos(angle) - math.cos(outer)) / (math.cos(inner) - math.cos(outer))
    t = min(max(t, 0.0), 1.0)
    return t * t


@pytest.mark.parametrize("inner,outer", [(0.3, 0.5), (math.radians(45), math.radians(50)),
                                         (math.radians(59), math.radians(60)), (0.0, 1.2)])
def test_mitsuba_spot_reproduces_gltf_falloff(inner, outer):
    mi.set_variant("scalar_rgb")
    from lpvlab.mitsuba_scene import light_dict

    position = np.array([0.5, 3.0, -1.0])
    axis = np.array([0.0, -1.0, 0.0])  # pointing down: the look_at frame must not matter
    light = Light("spot", (1.0, 1.0, 1.0), 5.0, tuple(position), tuple(axis), inner, outer)
    emitter = mi.load_dict(light_dict(light, 0, []))
    worst = _max_falloff_error(emitter, position, axis, inner, outer, 5.0)
    assert worst < 1e-3  # bilinear interpolation between texels of a 2048^2 table


def test_profile_texture_is_one_inside_the_inner_cone_and_zero_at_the_corners():
    texture = profile_texture(0.3, 0.5, resolution=64)
    assert texture.shape == (64, 64)
    assert texture[31:33, 31:33].min() == pytest.approx(1.0)
    assert texture[0, 0] == 0.0 and texture[-1, -1] == 0.0
    np.testing.assert_allclose(texture, texture[::-1, :])  # radially symmetric, so orientation cannot matter
    np.testing.assert_allclose(texture, texture.T)


def test_native_linear_falloff_would_fail_the_same_check():
    # Shows the check above can fail: Mitsuba's own ramp (beam_width = inner, cutoff = outer) is not t^2.
    mi.set_variant("scalar_rgb")
    inner, outer = 0.3, 0.5
    emitter = mi.load_dict({"type": "spot", "intensity": {"type": "rgb", "value": [5.0, 5.0, 5.0]},
                            "cutoff_angle": math.degrees(outer), "beam_width": math.degrees(inner),
                            "to_world": mi.ScalarTransform4f().look_at(origin=[0, 0, 0], target=[0, -1, 0],
                                                                       up=[1, 0, 0])})
    worst = _max_falloff_error(emitter, np.zeros(3), np.array([0.0, -1.0, 0.0]), inner, outer, 5.0)
    assert worst > 0.05
